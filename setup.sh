#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing (apt), builds with
# CMake + Ninja (+ ccache), then either starts the main program or runs every test headless.
#   ./setup.sh run [ARGS...]   build, then start the operator console on the simulators
#                              (default; without a display: says so and runs the paper's arc
#                              headless)
#   ./setup.sh test            build, then run the whole test suite headless (ctest), the
#                              concurrency tests under ThreadSanitizer and the fault tests
#                              under UndefinedBehaviorSanitizer
#   ./setup.sh build           build only
#   ./setup.sh tsan | ubsan    one of the sanitized test runs alone
#   ./setup.sh translations    refresh the console's Qt Linguist files from the sources
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

packages=(
  cmake ninja-build ccache g++ pkg-config
  libeigen3-dev libnlopt-cxx-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev liberfa-dev libsqlite3-dev
  qt6-base-dev qt6-3d-dev qt6-charts-dev libqt6opengl6-dev libgl1-mesa-dri
  xvfb xauth fonts-dejavu-core
  qt6-l10n-tools qt6-tools-dev qt6-tools-dev-tools fonts-wqy-microhei
  libqcustomplot-dev libqcustomplot2.1-qt6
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

# tsan: the concurrency tests (planner worker, SPSC ring, recorder queues, the observation
# queue shared between threads, machine service) under
# ThreadSanitizer; ubsan: the fault tests (fault matrix, device monitor, estimator, supervisor)
# under UndefinedBehaviorSanitizer. Each preset builds only its tests and filters them by name;
# the first report halts and fails the run.
sanitized() {
  local preset="$1"
  shift
  install_missing
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  ctest --preset "$preset" --timeout 900 "$@"
}

mode="${1:-run}"
[ $# -gt 0 ] && shift
case "$mode" in
  build) build ;;
  test)
    build
    export QT_QPA_PLATFORM=offscreen
    ctest --preset default --timeout 600 "$@"
    sanitized tsan
    sanitized ubsan
    ;;
  tsan | ubsan) sanitized "$mode" "$@" ;;
  run)
    build
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
      exec ./build/app/m3-console "$@"
    fi
    echo "setup: no display (DISPLAY and WAYLAND_DISPLAY unset): running the paper's arc headless instead of the console"
    mkdir -p out
    # A directory per run: a new run never replaces an earlier record.
    exec ./build/app/m3ctl simulate --scenario paper-arc \
      --out "out/paper-arc-$(date -u +%Y%m%dT%H%M%SZ)" "$@"
    ;;
  translations)
    install_missing
    /usr/lib/qt6/bin/lupdate -silent -no-obsolete -locations relative -I . ui app/console \
      -ts ui/i18n/m3_console_en.ts ui/i18n/m3_console_zh_CN.ts
    ;;
  *) echo "usage: $0 {run|test|build|tsan|ubsan|translations}" >&2; exit 2 ;;
esac
