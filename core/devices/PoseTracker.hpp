#pragma once
// The laser tracker with its 6-DOF target on the cabin (DESIGN §1: 330 Hz, 5 µm, 3″): the
// cabin frame's pose in the global frame, sample by sample.
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/Device.hpp"

namespace m3::devices {

enum class TrackerLock : std::uint8_t {
    Locked,      ///< the pose is a measurement
    BeamBroken,  ///< the beam to the target is interrupted: no measurement
    Searching,   ///< beam back, re-acquiring the target: no measurement yet
};
const char* toString(TrackerLock lock);

namespace tracker_fault {
constexpr std::uint32_t kBeamBroken = 1u << 0;     ///< lock lost (status, not latched)
constexpr std::uint32_t kNotResponding = 1u << 8;  ///< the tracker does not answer
}  // namespace tracker_fault

struct PoseSample {
    /// Counts every measurement cycle, delivered or not: a gap is a lost sample.
    std::uint64_t sequence = 0;
    double timestampS = 0.0;  ///< when the pose was measured (tracker clock)
    double receivedS = 0.0;   ///< when it became available here: receivedS - timestampS = latency
    TrackerLock lock = TrackerLock::Searching;
    /// Cabin frame in the global frame; NaN unless lock == Locked.
    Vec3 positionM = Vec3::Zero();
    Mat3 rotation = Mat3::Identity();
    /// One-sigma accuracy of this sample (per axis; orientation as a small rotation).
    double positionSigmaM = 0.0;
    double orientationSigmaRad = 0.0;
};

class PoseTracker : public Device {
  public:
    /// The newest delivered sample; never blocks. NoData before the first one. Check
    /// `sequence` for news and `lock` before using the pose.
    virtual Result latest(PoseSample& out) = 0;
};

}  // namespace m3::devices
