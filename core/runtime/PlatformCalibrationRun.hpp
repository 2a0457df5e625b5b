#pragma once
// The platform's kinematic calibration as a commissioning engineer runs it: with the machine
// Homed and the commissioning 6-DOF target on the feed platform, the legs are jogged one at a
// time through a fixed sequence of poses (every move a leg jog of the controller, so every pose
// passes the core's soft limits), and at each pose, at rest, the cabin's target, the feed's
// target and the legs' encoders are averaged. The pose of the feed target in the base frame,
//     B^-1 T_cabin^-1 T_feed       (B the configured base frame in the cabin frame),
// and the encoder lengths are what core/stewart/StewartCalibration fits the joints to. At the
// end, or when anything stops the run, the legs are jogged back to where they started.
//
// The run is the caller's clock: `cycle` advances the machine by one control period and runs
// the controller's cycle (a simulated world, or the real loop's wait). It uses no device the
// controller does not own except the feed target's tracker, which it activates and leaves
// inactive.
#include <functional>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/devices/PoseTracker.hpp"
#include "core/runtime/Controller.hpp"
#include "core/stewart/StewartCalibration.hpp"

namespace m3 {

struct PlatformCalibrationOptions {
    /// Poses measured, the start included. Each after the first is one leg jog away from the
    /// one before (legs in turn), so 48 poses move every leg 7 or 8 times.
    int poses = 48;
    /// Each jog's step and how far any leg may stray from where it started (m).
    double legStepM = 0.01;
    double legSpanM = 0.02;
    double jogSpeedFraction = 1.0;
    /// At each pose: wait for the platform and the cabin to rest, then average.
    double settleS = 1.0;
    double averageS = 1.0;
    /// A jog that does not end within this is an error (s).
    double jogTimeoutS = 30.0;
    CalibrationSettings fit;
};

struct PlatformCalibrationReport {
    bool ok = false;
    std::string reason;  ///< why not ok
    CalibrationResult fit;
    std::vector<CalibrationPose> poses;
    int jogsRefused = 0;  ///< a refused jog is taken the other way (and counted)
    double durationS = 0.0;
    /// What the corrections change where the legs started: the feed as the corrected forward
    /// kinematics puts it against the layout's, position (mm) and orientation (arcmin).
    double startShiftMm = 0.0;
    double startTiltArcmin = 0.0;
};

class PlatformCalibrationRun {
  public:
    using Cycle = std::function<void()>;

    PlatformCalibrationRun(Controller& controller, devices::PoseTracker& cabinTarget,
                           devices::PoseTracker& feedTarget, const Config& config, Cycle cycle,
                           double controlPeriodS);

    PlatformCalibrationReport run(const PlatformCalibrationOptions& options);

  private:
    struct Averages {
        bool ok = false;
        std::string reason;
        CalibrationPose pose;
    };
    /// Runs cycles for durationS.
    void waitS(double durationS);
    /// One leg jog to its end; false with the reason when refused or not ended in time.
    bool jogLeg(int leg, double stepM, double speedFraction, double timeoutS, std::string& reason);
    Averages average(double durationS);
    /// Jogs each leg back by its offset (zeroed as it goes); false with the reason.
    bool returnLegs(Vec6& offsetM, const PlatformCalibrationOptions& options, std::string& reason);

    Controller& controller_;
    devices::PoseTracker& cabinTarget_;
    devices::PoseTracker& feedTarget_;
    const Config& config_;
    Cycle cycle_;
    double periodS_;
    double elapsedS_ = 0.0;
};

}  // namespace m3
