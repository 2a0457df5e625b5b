#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing (apt), builds with
# CMake + Ninja (+ ccache), then either starts the main program or runs every test headless.
#   ./setup.sh run [ARGS...]   build, then start the main program on the simulators (default)
#   ./setup.sh test            build, then run the whole test suite headless (ctest), and the
#                              concurrency tests under ThreadSanitizer
#   ./setup.sh build           build only
#   ./setup.sh tsan            build the concurrency tests (planner worker, SPSC ring, recorder
#                              queues) with ThreadSanitizer in build-tsan and run them
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  cmake ninja-build ccache g++ pkg-config
  libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev liberfa-dev libsqlite3-dev
  qt6-base-dev qt6-3d-dev qt6-charts-dev libqt6opengl6-dev libgl1-mesa-dri
  xvfb xauth fonts-dejavu-core
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
  install_missing
  cmake --preset default >/dev/null
  cmake --build --preset default
}

# The concurrency tests (planner worker, SPSC ring, recorder queues) under ThreadSanitizer.
tsan() {
  install_missing
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  # The name filter is the tsan test preset's; halt on the first report, fail the run.
  ctest --preset tsan --timeout 900 "$@"
}

mode="${1:-run}"
[ $# -gt 0 ] && shift
case "$mode" in
  build) build ;;
  test)
    build
    export QT_QPA_PLATFORM=offscreen
    ctest --preset default --timeout 600 "$@"
    tsan
    ;;
  tsan) tsan "$@" ;;
  run)
    build
    mkdir -p out
    # A directory per run: a new run never replaces an earlier record.
    exec ./build/app/m3ctl simulate --scenario paper-arc \
      --out "out/paper-arc-$(date -u +%Y%m%dT%H%M%SZ)" "$@"
    ;;
  *) echo "usage: $0 {run|test|build|tsan}" >&2; exit 2 ;;
esac
