#pragma once
// Watches what the devices answer, for what their own alarms cannot say (issue 8): silence (a
// watchdog per device), a device in Error, stale feedback, corrupt frames, and feedback the
// commands cannot explain (an encoder that jumps farther than its axis can move in the time,
// or stands still while its axis is driven). Each finding is a condition for the supervisor
// that names the device and the channel. Feedback that fails a check is not used: the
// controller keeps the last good one, so no arithmetic is ever done on unchecked device values
// (a NaN time stamp, an INT64_MIN count).
//
// Detection times (at 330 Hz, the field model's defaults): not answering, stale, in Error:
// the watchdog (10 ms) plus one cycle; corrupt frame, impossible count, jump: the first read
// that shows it; a frozen winch encoder: once the card has emitted winchFrozenPulses (0.5 mm of
// cable) without the count moving; a frozen leg encoder: once its setpoint has moved
// legFrozenM (30 µm, 50 counts) from where the count last moved and the count has stood for
// legFrozenMinS (0.1 s). A leg that reverses stands still for a while at its turning point
// while its setpoint is already on its way back: a heavy platform's leg turning at 10 mm/s^2
// reads under one count (0.6 µm) a cycle for about 40 ms.
//
// Allocation-free, no exceptions: it runs in the control loop.
#include <array>
#include <cstdint>

#include "core/config/Config.hpp"
#include "core/devices/CableDrives.hpp"
#include "core/devices/PoseTracker.hpp"
#include "core/devices/StewartController.hpp"
#include "core/runtime/SafetyLimits.hpp"
#include "core/runtime/Supervisor.hpp"

namespace m3 {

struct DeviceMonitorSettings {
    double drivesWatchdogS = 0.01;
    double legsWatchdogS = 0.01;
    double trackerWatchdogS = 0.05;
    double winchMetresPerPulse = 1e-5;
    /// The shaft's fastest (pulses per second): no count moves faster.
    double winchMaxPulseHz = 1e5;
    /// |count| beyond this is not a count: the drum's whole rope and then some.
    double winchPlausibleCounts = 1e8;
    /// Pulses emitted without the encoder moving that mean it is frozen.
    double winchFrozenPulses = 60.0;
    double legCountsPerM = 1.6e6;
    double legMaxSpeedMPerS = 0.3;
    double legPlausibleCounts = 1e6;
    double legFrozenM = 3e-5;
    double legFrozenMinS = 0.1;

    static DeviceMonitorSettings fromConfig(const Config& config, const SafetyLimits& limits);
};

class DeviceMonitor {
  public:
    explicit DeviceMonitor(const DeviceMonitorSettings& settings = {});

    /// Homing moved a zero: the next counts start a new reference (no jump, nothing frozen).
    void rebaseDrives();
    void rebaseLegs();
    /// The card discarded its pending pulses (a stop): they were not emitted.
    void drivesStopped();

    /// One read of the cable drives. `orderedSinceLastRead`: pulses the controller ordered per
    /// channel since the previous call. True when `feedback` may be used.
    bool checkDrives(const devices::Result& read, const devices::CableDrivesFeedback& feedback,
                     const devices::DeviceStatus& status,
                     const std::array<std::int64_t, kCableCount>& orderedSinceLastRead,
                     double nowS);
    /// One read of the legs. `commandedCounts`: the newest streamed setpoints, when `streaming`
    /// (the legs are driven). True when `feedback` may be used.
    bool checkLegs(const devices::Result& read, const devices::StewartFeedback& feedback,
                   const devices::DeviceStatus& status,
                   const std::array<std::int64_t, kLegCount>& commandedCounts, bool streaming,
                   double nowS);
    /// The tracker's answer to latest() (NoData before the first sample is no failure).
    void checkTracker(const devices::Result& latest, const devices::DeviceStatus& status,
                      double nowS);

    /// A command's result: a refusal is a condition at once; a lost message only once the
    /// device's watchdog has run out without an answer. `what` names the command in the text.
    void noteDrivesCommand(const devices::Result& result, double nowS,
                           const char* what = "a winch order");
    void noteLegsCommand(const devices::Result& result, double nowS,
                         const char* what = "the leg setpoints");

    /// The conditions found since the last call (command results included) go to `out`.
    void reportInto(SafetyInputs& out);

  private:
    struct Watch {
        double lastAnswerS = -1.0;  ///< -1: not asked yet
        devices::Reason lastFailure;
    };
    void add(AlarmCode code, int axis, const SafetyText& text);
    /// Not answering for longer than the watchdog (true: a condition was added).
    bool silent(Watch& watch, const devices::Result& result, double watchdogS, double nowS,
                const char* device);
    void inError(const devices::DeviceStatus& status, const char* device);
    /// What every frame passes first: an answer within the watchdog, a finite time stamp no
    /// older than the watchdog (and the device's Error state reported). True: examine it.
    bool frameArrived(Watch& watch, const devices::Result& read,
                      const devices::DeviceStatus& status, double timestampS, double watchdogS,
                      double nowS, const char* device, const char* what);

    DeviceMonitorSettings settings_;
    std::array<ReportedCondition, SafetyInputs::kMaxReported> found_{};
    int foundCount_ = 0;
    SafetyText scratch_;

    Watch drivesWatch_, legsWatch_, trackerWatch_;

    // Cable drives: the previous good read and what has been emitted since each count moved.
    bool drivesSeeded_ = false;
    double drivesTimeS_ = 0.0;
    std::array<std::int64_t, kCableCount> winchCounts_{};
    std::array<std::int64_t, kCableCount> winchPending_{};
    std::array<std::int64_t, kCableCount> emittedSinceMove_{};

    // Legs: the previous good read and where the setpoint was when each count last moved.
    bool legsSeeded_ = false;
    double legsTimeS_ = 0.0;
    std::array<std::int64_t, kLegCount> legCounts_{};
    std::array<std::int64_t, kLegCount> commandAtMove_{};
    std::array<double, kLegCount> countMovedAtS_{};  ///< feedback time the count last moved
    bool wasStreaming_ = false;
};

}  // namespace m3
