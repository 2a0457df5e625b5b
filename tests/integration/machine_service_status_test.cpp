// The machine service's status figures, simulation commands and alarm acknowledgement, on the
// simulated world in real time (real threads, the wall clock). Each test brings its own
// service up (reset, enable, home: a few seconds) and runs for some seconds more.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <vector>

#include "app/service/MachineService.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/MachineServiceWaits.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-machine-service-status"));

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using test::latest;
using test::waitFor;
using test::wallSince;

const Config& fieldModel() {
    return test::shippedFiftyMetreModel();
}

std::unique_ptr<app::MachineService> makeService(const std::string& name) {
    app::MachineServiceOptions options;
    options.session.seed = 5;
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601("2026-12-18T01:00:00Z", t, error)) << error;
    options.utcStartUnixS = t;
    options.queuePath = (test::ScratchFiles::freshDir(name) / "queue.sqlite").string();
    return std::make_unique<app::MachineService>(
        fieldModel(), sim::loadSimSettings(test::defaultConfigPath()), options);
}

/// The cabin's true speed (SIMULATION ONLY) over `seconds`: its standard deviation per axis,
/// summed in quadrature (the vibration), and the wind's mean speed seen.
struct Motion {
    double vibrationMmPerS = 0.0;
    double windMPerS = 0.0;
};
Motion watchMotion(app::MachineService& service, double seconds) {
    std::vector<Vec3> v;
    double wind = 0.0;
    std::uint64_t lastSequence = 0;
    const auto t0 = Clock::now();
    while (wallSince(t0) < seconds) {
        app::ServiceSnapshot s;
        if (service.latest(s) && s.sequence != lastSequence) {
            lastSequence = s.sequence;
            v.push_back(s.plantCabinVelocityMPerS);
            wind += s.plantWindVelocityMPerS.head<2>().norm();
        }
        std::this_thread::sleep_for(5ms);
    }
    Motion m;
    if (v.empty()) return m;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double var = 0.0;
    for (const Vec3& x : v) var += (x - mean).squaredNorm();
    m.vibrationMmPerS = 1e3 * std::sqrt(var / static_cast<double>(v.size()));
    m.windMPerS = wind / static_cast<double>(v.size());
    return m;
}

TEST(MachineServiceStatus, TheStatusFiguresAreTheControllersAndPlausibleAndTheWindMovesTheCabin) {
    const auto t0 = Clock::now();
    auto service = makeService("figures");
    service->start();
    std::string reason;
    ASSERT_TRUE(service->bringUp(reason)) << reason;
    std::this_thread::sleep_for(1500ms);  // the tracker's rate window fills
    service->drainSeries([](const app::SeriesSample&) {});
    const app::ServiceSnapshot s = latest(*service);
    const Config& config = fieldModel();
    ASSERT_EQ(s.state, SupervisorState::Homed);

    // Cables: the controller's tension (no path loaded: the limits' mid-point, as the
    // supervisor sees it), inside the limits; the winches powered, homed, without fault.
    EXPECT_FALSE(s.tensionFromPlan);
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        EXPECT_GE(s.cableTensionN[k], config.cable.minTensionN) << "cable " << i + 1;
        EXPECT_LE(s.cableTensionN[k], config.cable.maxTensionN) << "cable " << i + 1;
        EXPECT_DOUBLE_EQ(s.cableTensionN[k],
                         0.5 * (config.cable.minTensionN + config.cable.maxTensionN));
        EXPECT_TRUE(s.winches[k].enabled);
        EXPECT_FALSE(s.winches[k].fault) << s.winches[k].faultBits;
        EXPECT_FALSE(s.winches[k].moving);
    }
    // Legs: measured at the home pose, within the stroke, following their setpoints.
    for (int i = 0; i < kLegCount; ++i) {
        const service::LegStatus& l = s.legs[static_cast<std::size_t>(i)];
        EXPECT_TRUE(l.known) << "leg " << i + 1;
        EXPECT_GT(l.lengthM, config.stewart.legMinM) << "leg " << i + 1;
        EXPECT_LT(l.lengthM, config.stewart.legMaxM) << "leg " << i + 1;
        EXPECT_NEAR(l.targetM, s.legTargetsM[i], 1e-12);
        EXPECT_LT(std::abs(l.followingErrorM), 1e-3) << "leg " << i + 1;
        EXPECT_NEAR(l.followingErrorM, l.targetM - l.lengthM, 1e-12);
    }
    // Tracker: locked, at its configured rate, with the simulator's latency (4 ms).
    std::printf("  tracker %.1f Hz (configured %.0f), latency %.2f ms, age %.2f ms\n",
                s.tracker.rateHz, s.tracker.configuredRateHz, s.tracker.latencyMs, s.tracker.ageMs);
    EXPECT_TRUE(s.tracker.answering);
    EXPECT_EQ(s.tracker.lock, static_cast<std::uint8_t>(devices::TrackerLock::Locked));
    EXPECT_EQ(s.tracker.configuredRateHz, config.tracker.rateHz);
    EXPECT_NEAR(s.tracker.rateHz, config.tracker.rateHz, 0.05 * config.tracker.rateHz);
    EXPECT_GT(s.tracker.latencyMs, 1.0);
    EXPECT_LT(s.tracker.latencyMs, 20.0);
    // Planner: nothing loaded, nothing planned; no wait.
    EXPECT_FALSE(s.planner.havePlan);
    EXPECT_EQ(s.planner.waitCount, 0);
    // The loop's period is there for the status page too.
    EXPECT_NEAR(s.timing.periodMsMean, 1e3 * s.controlPeriodS, 0.1 * 1e3 * s.controlPeriodS);

    // The series: the same tensions, the measured leg strokes, every cycle.
    EXPECT_FALSE(s.tensionFromPlan);
    std::this_thread::sleep_for(200ms);
    std::size_t n = 0;
    bool tensionsSame = true, strokesInside = true;
    service->drainSeries([&](const app::SeriesSample& x) {
        ++n;
        for (int i = 0; i < 6; ++i) {
            const auto k = static_cast<std::size_t>(i);
            // Without a plan the series has no tension to plot (NaN); with one, the plan's.
            tensionsSame =
                tensionsSame &&
                (s.tensionFromPlan ? x.tensionsN[k] == static_cast<float>(s.cableTensionN[k])
                                   : std::isnan(x.tensionsN[k]));
            strokesInside = strokesInside && x.legStrokesM[k] > config.stewart.legMinM &&
                            x.legStrokesM[k] < config.stewart.legMaxM;
        }
    });
    EXPECT_GT(n, 50u);
    EXPECT_TRUE(tensionsSame);
    EXPECT_TRUE(strokesInside);

    // Wind: refused with the reason when not a speed; accepted, it moves the plant's wind and
    // the cabin's vibration.
    service::SimWind bad;
    bad.meanSpeedMPerS = std::numeric_limits<double>::quiet_NaN();
    app::CommandReply r = service->submit(app::Command::setWind(bad)).get();
    EXPECT_FALSE(r.accepted);
    EXPECT_NE(r.reason.find("mean speed"), std::string::npos) << r.reason;
    bad.meanSpeedMPerS = -1.0;
    r = service->submit(app::Command::setWind(bad)).get();
    EXPECT_FALSE(r.accepted);
    EXPECT_NE(r.reason.find("mean speed"), std::string::npos) << r.reason;
    std::printf("  wind refused: %s\n", r.reason.c_str());
    EXPECT_NEAR(latest(*service).plantWind.meanSpeedMPerS, 1.2, 1e-12);  // unchanged

    service::SimWind calm;
    calm.meanSpeedMPerS = 0.0;
    r = service->submit(app::Command::setWind(calm)).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    std::this_thread::sleep_for(1000ms);
    const Motion still = watchMotion(*service, 2.0);
    service::SimWind storm;
    storm.meanSpeedMPerS = 15.0;
    storm.towardsAzimuthDeg = 30.0;
    storm.turbulenceIntensity = 0.3;
    r = service->submit(app::Command::setWind(storm)).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    app::ServiceSnapshot windy;
    ASSERT_TRUE(waitFor(
        *service, 1.0,
        [](const app::ServiceSnapshot& x) { return x.plantWind.meanSpeedMPerS == 15.0; }, &windy));
    EXPECT_EQ(windy.plantWind.meanSpeedMPerS, 15.0);
    EXPECT_EQ(windy.plantWind.towardsAzimuthDeg, 30.0);
    EXPECT_EQ(windy.plantWind.turbulenceIntensity, 0.3);
    const Motion blown = watchMotion(*service, 3.0);
    std::printf(
        "  calm: wind %.2f m/s, cabin vibration %.3f mm/s; 15 m/s: wind %.2f m/s, "
        "vibration %.3f mm/s\n",
        still.windMPerS, still.vibrationMmPerS, blown.windMPerS, blown.vibrationMmPerS);
    EXPECT_LT(still.windMPerS, 0.5);
    EXPECT_GT(blown.windMPerS, 10.0);
    EXPECT_GT(blown.vibrationMmPerS, 2.0 * still.vibrationMmPerS);
    service->stop();
    std::printf("  %.1f s of wall time\n", wallSince(t0));
}

TEST(MachineServiceStatus, AnInjectedWinchFaultRaisesItsAlarmFaultsTheMachineAndClears) {
    const auto t0 = Clock::now();
    auto service = makeService("faults");
    service->start();
    std::string reason;
    ASSERT_TRUE(service->bringUp(reason)) << reason;
    const app::ServiceSnapshot before = latest(*service);
    EXPECT_EQ(before.simFaultCount, 0);
    const std::int64_t alarmsBefore = before.alarmsTotal;

    // Refused with the simulators' reason: a winch fault on the tracker, a channel out of range.
    service::SimFault wrongDevice;
    wrongDevice.device = service::SimFaultDevice::PoseTracker;
    wrongDevice.mode = service::SimFaultMode::WinchFault;
    app::CommandReply r = service->submit(app::Command::injectFault(wrongDevice)).get();
    EXPECT_FALSE(r.accepted);
    EXPECT_FALSE(r.reason.empty());
    std::printf("  refused: %s\n", r.reason.c_str());
    service::SimFault badChannel;
    badChannel.mode = service::SimFaultMode::WinchFault;
    badChannel.channel = 9;
    r = service->submit(app::Command::injectFault(badChannel)).get();
    EXPECT_FALSE(r.accepted);
    std::printf("  refused: %s\n", r.reason.c_str());

    // Winch 3's drive trips while the legs hold the home pose (Homed: the drives powered).
    service::SimFault trip;
    trip.device = service::SimFaultDevice::CableDrives;
    trip.mode = service::SimFaultMode::WinchFault;
    trip.channel = 2;
    r = service->submit(app::Command::injectFault(trip)).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    const std::int64_t tripId = r.id;
    app::ServiceSnapshot s;
    ASSERT_TRUE(waitFor(
        *service, 3.0,
        [](const app::ServiceSnapshot& x) { return x.state == SupervisorState::Fault; }, &s))
        << toString(s.state);
    // Listed as acting; the winch shows its fault; the alarm is listed, unacknowledged.
    ASSERT_EQ(s.simFaultCount, 1);
    EXPECT_EQ(static_cast<std::int64_t>(s.simFaults[0].id), tripId);
    EXPECT_TRUE(s.simFaults[0].acting);
    EXPECT_EQ(s.simFaults[0].fault.mode, service::SimFaultMode::WinchFault);
    EXPECT_EQ(s.simFaults[0].fault.channel, 2);
    EXPECT_TRUE(s.winches[2].fault);
    EXPECT_FALSE(s.winches[0].fault);
    EXPECT_FALSE(s.winches[2].enabled);  // Fault: every drive off
    EXPECT_GT(s.alarmsTotal, alarmsBefore);
    const service::AlarmEntry* winchAlarm = nullptr;
    for (int k = 0; k < s.alarmListCount; ++k)
        if (s.alarmList[static_cast<std::size_t>(k)].code == AlarmCode::WinchDriveFault)
            winchAlarm = &s.alarmList[static_cast<std::size_t>(k)];
    ASSERT_NE(winchAlarm, nullptr);
    std::printf("  alarm %llu (%s, axis %d): %s\n",
                static_cast<unsigned long long>(winchAlarm->sequence),
                toString(winchAlarm->severity), winchAlarm->axis, winchAlarm->text.c_str());
    EXPECT_EQ(winchAlarm->axis, 3);
    EXPECT_EQ(winchAlarm->severity, AlarmSeverity::Fault);
    EXPECT_TRUE(winchAlarm->active);
    EXPECT_FALSE(winchAlarm->acknowledged);
    EXPECT_GT(winchAlarm->utcUnixS, 0.0);
    EXPECT_GE(s.unacknowledgedAlarms, 1);
    const std::uint64_t sequence = winchAlarm->sequence;
    const int unackedBefore = s.unacknowledgedAlarms;
    // The supervisor's reset takes Fault to Disabled, but the drive stays tripped while the
    // fault acts: enable is refused with the condition's reason.
    r = service->submit(app::Command::operatorCommand(OperatorCommand::Reset)).get();
    EXPECT_TRUE(r.accepted) << r.reason;
    EXPECT_EQ(r.stateAfter, SupervisorState::Disabled);
    std::this_thread::sleep_for(100ms);
    r = service->submit(app::Command::operatorCommand(OperatorCommand::Enable)).get();
    EXPECT_FALSE(r.accepted);
    std::printf("  enable while tripped: %s\n", r.reason.c_str());
    EXPECT_TRUE(latest(*service).winches[2].fault);

    // Acknowledge: the one alarm, then an unknown one refused, then all.
    r = service->submit(app::Command::acknowledge(static_cast<std::int64_t>(sequence))).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    ASSERT_TRUE(waitFor(
        *service, 1.0,
        [&](const app::ServiceSnapshot& x) {
            for (int k = 0; k < x.alarmListCount; ++k)
                if (x.alarmList[static_cast<std::size_t>(k)].sequence == sequence)
                    return x.alarmList[static_cast<std::size_t>(k)].acknowledged;
            return false;
        },
        &s));
    EXPECT_EQ(s.unacknowledgedAlarms, unackedBefore - 1);
    r = service->submit(app::Command::acknowledge(100000)).get();
    EXPECT_FALSE(r.accepted);
    EXPECT_NE(r.reason.find("no alarm 100000"), std::string::npos) << r.reason;
    r = service->submit(app::Command::acknowledgeAll()).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    ASSERT_TRUE(waitFor(*service, 1.0,
                        [](const app::ServiceSnapshot& x) { return x.unacknowledgedAlarms == 0; }));

    // Cleared: no fault listed; the drive's alarm stays latched until the devices are reset
    // (an e-stop and a reset: in Disabled there is nothing to reset), then the winch is
    // healthy, the alarm's condition gone and enable accepted.
    r = service->submit(app::Command::clearFault(s.simFaults[0].id)).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    r = service->submit(app::Command::clearFault(s.simFaults[0].id)).get();
    EXPECT_FALSE(r.accepted);  // already gone
    std::printf("  clear again: %s\n", r.reason.c_str());
    ASSERT_TRUE(waitFor(
        *service, 2.0, [](const app::ServiceSnapshot& x) { return x.simFaultCount == 0; }, &s));
    EXPECT_TRUE(s.winches[2].fault);  // latched in the drive
    for (OperatorCommand c : {OperatorCommand::EStop, OperatorCommand::Reset}) {
        r = service->submit(app::Command::operatorCommand(c)).get();
        EXPECT_TRUE(r.accepted) << toString(c) << ": " << r.reason;
    }
    ASSERT_TRUE(waitFor(
        *service, 2.0,
        [&](const app::ServiceSnapshot& x) {
            if (x.winches[2].fault) return false;
            for (int k = 0; k < x.alarmListCount; ++k)
                if (x.alarmList[static_cast<std::size_t>(k)].sequence == sequence)
                    return !x.alarmList[static_cast<std::size_t>(k)].active;
            return false;
        },
        &s));
    r = service->submit(app::Command::operatorCommand(OperatorCommand::Enable)).get();
    EXPECT_TRUE(r.accepted) << r.reason;
    EXPECT_EQ(r.stateAfter, SupervisorState::Enabled);

    // A beam break: the tracker says so, its rate falls; cleared, it locks again.
    service::SimFault beam;
    beam.device = service::SimFaultDevice::PoseTracker;
    beam.mode = service::SimFaultMode::BeamBreak;
    beam.durationS = 1.5;
    r = service->submit(app::Command::injectFault(beam)).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    ASSERT_TRUE(waitFor(
        *service, 1.0,
        [](const app::ServiceSnapshot& x) {
            return x.tracker.lock == static_cast<std::uint8_t>(devices::TrackerLock::BeamBroken);
        },
        &s));
    EXPECT_EQ(s.simFaultCount, 1);
    ASSERT_TRUE(waitFor(
        *service, 3.0, [](const app::ServiceSnapshot& x) { return x.tracker.rateHz < 100.0; }, &s))
        << s.tracker.rateHz;
    r = service->submit(app::Command::clearAllFaults()).get();
    ASSERT_TRUE(r.accepted) << r.reason;
    ASSERT_TRUE(waitFor(
        *service, 5.0,
        [](const app::ServiceSnapshot& x) {
            return x.simFaultCount == 0 &&
                   x.tracker.lock == static_cast<std::uint8_t>(devices::TrackerLock::Locked);
        },
        &s));
    service->stop();
    std::printf("  %.1f s of wall time\n", wallSince(t0));
}

}  // namespace
}  // namespace m3
