// Commissioning jogs on the whole stack, in simulated time: the simulated world powered up
// at the zenith, the machine homed and the platform at its home pose, then jogs of every kind
// measured on the plant and its devices (encoders, the plant's true cabin and platform).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "core/devices/DeviceUnits.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "tests/core/AllocationCounter.hpp"
#include "tests/integration/SessionFixture.hpp"

namespace m3 {
namespace {

bool contains(const SafetyText& text, const char* part) {
    return std::string(text.c_str()).find(part) != std::string::npos;
}

class Jog : public ::testing::Test {
  protected:
    void SetUp() override { start(loadConfig(test::defaultConfigPath())); }

    void start(const Config& c) {
        config = c;
        app::ScenarioOptions options;
        options.scenario = app::Scenario::Observations;
        session.reset();
        session = std::make_unique<app::SimSession>(
            config, sim::loadSimSettings(test::defaultConfigPath()), options);
        std::string reason;
        ASSERT_TRUE(session->bringUp(reason)) << reason;
        // The positioning move to the home pose after homing, then a second to settle.
        const Vec6 home = inverseKinematics(controller().stewart(), config.stewart.homePose);
        for (int k = 0; k < 400; ++k) {
            session->advance(0.1);
            const ControllerSnapshot& s = controller().snapshot();
            if (!s.legsCommanded && (s.legTargetsM - home).cwiseAbs().maxCoeff() < 1e-9) break;
        }
        session->advance(1.0);
        ASSERT_EQ(state(), SupervisorState::Homed);
    }

    Controller& controller() { return session->controller(); }
    SupervisorState state() { return controller().supervisor().state(); }
    const JogStatus& jog() { return controller().snapshot().jog; }

    Vec6 legEncodersM() {
        devices::StewartFeedback f;
        EXPECT_TRUE(session->world().stewartController().read(f).ok());
        const devices::LegUnits units(config.stewart);
        Vec6 out;
        for (int i = 0; i < kLegCount; ++i) out[i] = units.lengthFromCounts(f.lengthCounts[i]);
        return out;
    }
    std::array<std::int64_t, kCableCount> winchEncoders() {
        devices::CableDrivesFeedback f;
        EXPECT_TRUE(session->world().cableDrives().read(f).ok());
        return f.encoderCounts;
    }
    sim::PlantSnapshot truth() { return session->plant().snapshot(); }

    /// Runs until the jog is no longer active (at most maxS), then settleS more.
    void runOut(double maxS, double settleS) {
        for (double t = 0.0; t < maxS && jog().active; t += 0.01) session->advance(0.01);
        EXPECT_FALSE(jog().active);
        session->advance(settleS);
    }

    /// Keeps a continuous jog alive for durationS, renewing every 0.1 s.
    void holdFor(double durationS) {
        for (double t = 0.0; t < durationS; t += 0.1) {
            controller().jogRenew();
            session->advance(0.1);
        }
    }

    Config config;
    std::unique_ptr<app::SimSession> session;
};

TEST_F(Jog, LegIncrementMovesItsEncoderByExactlyOneStep) {
    const Vec6 before = legEncodersM();
    const double step = 0.001;
    const CommandResult r = controller().jog(JogRequest::increment(JogKind::Leg, 1, step));
    ASSERT_TRUE(r.accepted) << r.reason.c_str();
    session->advance(0.05);
    EXPECT_TRUE(jog().active);
    runOut(5.0, 1.0);
    const Vec6 moved = legEncodersM() - before;
    const double count = 1.0 / config.stewart.encoderCountsPerM;  // 0.61 µm
    EXPECT_NEAR(moved[1], step, 2.0 * count) << "leg 2 moved " << 1e3 * moved[1] << " mm";
    for (int i = 0; i < kLegCount; ++i)
        if (i != 1) {
            EXPECT_NEAR(moved[i], 0.0, 2.0 * count) << "leg " << i + 1;
        }
    // The readout: commanded beside the encoders', and it stays there (no move back home).
    EXPECT_EQ(jog().kind, JogKind::Leg);
    EXPECT_NEAR(jog().commanded[1] - jog().actual[1], 0.0, 2.0 * count);
    session->advance(2.0);
    EXPECT_NEAR((legEncodersM() - before)[1], step, 2.0 * count);
    std::printf("[ measured ] leg 2 step %.4f mm: encoder moved %.5f mm\n", 1e3 * step,
                1e3 * moved[1]);
}

TEST_F(Jog, CableIncrementPaysOutTheStepInWholePulses) {
    const auto before = winchEncoders();
    const double lengthBefore = truth().unstretchedLengthM[2];
    const double step = 0.001;
    const CommandResult r = controller().jog(JogRequest::increment(JogKind::Cable, 2, step));
    ASSERT_TRUE(r.accepted) << r.reason.c_str();
    runOut(10.0, 1.0);
    const auto after = winchEncoders();
    const devices::CableUnits units(config.winch);
    const std::int64_t expected = std::llround(units.pulsesFromMetres(step));  // 119 pulses
    EXPECT_NEAR(static_cast<double>(after[2] - before[2]), static_cast<double>(expected), 1.0);
    for (int i = 0; i < kCableCount; ++i)
        if (i != 2) {
            EXPECT_NEAR(static_cast<double>(after[i] - before[i]), 0.0, 1.0) << i;
        }
    // The plant's own rope: its winding radius differs from the controller's drum (DESIGN
    // 3.10, a few per cent), so the true pay-out is the step within that.
    const double paid = truth().unstretchedLengthM[2] - lengthBefore;
    EXPECT_NEAR(paid, step, 0.05 * step);
    EXPECT_TRUE(jog().cableLengthsAbsolute);
    std::printf("[ measured ] cable 3 step 1 mm: %lld pulses (ideal %.2f), plant pay-out %.4f mm\n",
                static_cast<long long>(after[2] - before[2]), units.pulsesFromMetres(step),
                1e3 * paid);
}

TEST_F(Jog, CabinIncrementMovesTheTrueCabinByTheStep) {
    session->advance(2.0);
    const Vec6 before = truth().cabinPose;
    const double step = 0.01;
    const CommandResult r =
        controller().jog(JogRequest::increment(JogKind::CabinCartesian, 0, step));
    ASSERT_TRUE(r.accepted) << r.reason.c_str();
    runOut(20.0, 4.0);
    const Vec6 moved = truth().cabinPose - before;
    std::printf("[ measured ] cabin x step 10 mm: true cabin moved x %.3f y %.3f z %.3f mm\n",
                1e3 * moved[0], 1e3 * moved[1], 1e3 * moved[2]);
    // Tolerance: the plant is not the model (winding radius, rope modulus and weight, tower
    // survey): the lengths that move the model's cabin by 10 mm move the plant's by a few per
    // cent more or less; 1 mm (10 %) bounds that with the cabin's residual motion.
    EXPECT_NEAR(moved[0], step, 0.001);
    EXPECT_NEAR(moved[1], 0.0, 0.001);
    EXPECT_NEAR(moved[2], 0.0, 0.001);
    EXPECT_NEAR(jog().commanded[0] - jog().actual[0], 0.0, 0.003);
}

TEST_F(Jog, PlatformIncrementMovesTheTruePlatformByTheStep) {
    const Vec6 before = truth().platformPose;
    const double step = 0.005;
    const CommandResult r =
        controller().jog(JogRequest::increment(JogKind::PlatformCartesian, 2, step));
    ASSERT_TRUE(r.accepted) << r.reason.c_str();
    runOut(5.0, 1.0);
    const Vec6 moved = truth().platformPose - before;
    std::printf("[ measured ] platform z step 5 mm: true platform moved x %.4f y %.4f z %.4f mm\n",
                1e3 * moved[0], 1e3 * moved[1], 1e3 * moved[2]);
    // The legs' encoders give the step to a count; the plant's joints are its own (calibration).
    EXPECT_NEAR(moved[2], step, 0.0001);
    EXPECT_NEAR(moved[0], 0.0, 0.0001);
    EXPECT_NEAR(moved[1], 0.0, 0.0001);
    EXPECT_NEAR(jog().commanded[2] - jog().actual[2], 0.0, 1e-5);
}

TEST_F(Jog, ContinuousMovesWhileRenewedAndTheDeadmanStopsIt) {
    const Vec6 start = legEncodersM();
    const CommandResult r = controller().jog(JogRequest::continuous(JogKind::Leg, 0, +1, 1.0));
    ASSERT_TRUE(r.accepted) << r.reason.c_str();
    holdFor(2.0);
    const double atLastRenew = legEncodersM()[0];
    EXPECT_TRUE(jog().active);
    EXPECT_GT(atLastRenew - start[0], 0.010);  // 2 s at up to 10 mm/s after a 0.5 s ramp
    // No renewal from here on: the core stops it after the deadman and its ramp down.
    runOut(3.0, 1.0);
    const double after = legEncodersM()[0] - atLastRenew;
    const double v = config.jog.legMaxSpeedMPerS;
    const double bound =
        v * (config.jog.deadmanS + 0.1) + v * v / (2.0 * config.jog.legAccelMPerS2);
    std::printf(
        "[ measured ] leg continuous at %.1f mm/s: %.3f mm after the last renewal "
        "(bound %.3f mm)\n",
        1e3 * v, 1e3 * after, 1e3 * bound);
    EXPECT_LE(after, bound);
    EXPECT_TRUE(contains(jog().reason, "not renewed")) << jog().reason.c_str();
    // And stays stopped.
    const double stopped = legEncodersM()[0];
    session->advance(1.0);
    EXPECT_NEAR(legEncodersM()[0], stopped, 2e-6);
}

TEST_F(Jog, TheSamePressAgainRenewsAndSetsTheSpeed) {
    const JogRequest fast = JogRequest::continuous(JogKind::Leg, 2, -1, 1.0);
    ASSERT_TRUE(controller().jog(fast).accepted);
    holdFor(1.0);
    EXPECT_NEAR(jog().speedMPerS, -config.jog.legMaxSpeedMPerS, 1e-9);
    // The slow end of the speed control: 1 % of 10 mm/s; repeated as a key's auto-repeat.
    const JogRequest slow = JogRequest::continuous(JogKind::Leg, 2, -1, 0.01);
    for (int k = 0; k < 10; ++k) {
        EXPECT_TRUE(controller().jog(slow).accepted);
        session->advance(0.1);
    }
    EXPECT_TRUE(jog().active);
    EXPECT_NEAR(jog().speedMPerS, -0.0001, 1e-9);
    const double a = legEncodersM()[2];
    for (int k = 0; k < 10; ++k) {
        EXPECT_TRUE(controller().jog(slow).accepted);
        session->advance(0.1);
    }
    EXPECT_NEAR(legEncodersM()[2] - a, -0.0001, 3e-6);  // 0.1 mm in 1 s
    // Another axis while it moves is refused.
    const CommandResult other = controller().jog(JogRequest::increment(JogKind::Leg, 0, 0.001));
    EXPECT_FALSE(other.accepted);
    EXPECT_TRUE(contains(other.reason, "leg 3 is still moving")) << other.reason.c_str();
}

TEST_F(Jog, ReleaseStopsAContinuousJogWithinItsRamp) {
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Leg, 3, -1, 0.5)).accepted);
    holdFor(1.5);
    const double atRelease = legEncodersM()[3];
    controller().stopJog("released");
    runOut(2.0, 0.5);
    const double v = 0.5 * config.jog.legMaxSpeedMPerS;
    const double travel = std::abs(legEncodersM()[3] - atRelease);
    std::printf("[ measured ] leg release at %.1f mm/s: %.3f mm to rest\n", 1e3 * v, 1e3 * travel);
    EXPECT_LE(travel, v * v / (2.0 * config.jog.legAccelMPerS2) + v * 0.02 + 2e-5);
    EXPECT_TRUE(contains(jog().reason, "released")) << jog().reason.c_str();
}

TEST_F(Jog, CableContinuousMovesWhileRenewedAndStopsOnRelease) {
    const auto start = winchEncoders();
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Cable, 4, +1, 0.5)).accepted)
        << jog().reason.c_str();
    holdFor(2.0);
    const auto held = winchEncoders();
    EXPECT_GT(held[4] - start[4], 500);  // more than 4 mm of cable
    controller().stopJog("focus lost");
    runOut(3.0, 1.0);
    const auto after = winchEncoders();
    const devices::CableUnits units(config.winch);
    const double v = 0.5 * config.jog.cableMaxSpeedMPerS;
    const double ramp = v * v / (2.0 * config.jog.cableAccelMPerS2);
    const double moved = units.metresFromPulses(static_cast<double>(after[4] - held[4]));
    EXPECT_LE(moved, ramp + v * 0.05);
    EXPECT_TRUE(contains(jog().reason, "focus lost"));
    // The pulses ordered were all wound: commanded equals the encoder's within a pulse.
    EXPECT_NEAR(jog().commanded[4], jog().actual[4], 2.0 / units.pulsesPerMetre());
}

TEST_F(Jog, ContinuousJogStopsAtTheLegSoftLimitAndAnIncrementBeyondIsRefused) {
    // A stroke margin that puts the soft stroke end 6 mm beyond the home pose's length, so
    // that the stroke (not the platform's cones) is what stops the leg.
    Config narrowed = config;
    narrowed.jog.legMarginM = 0.120;
    start(narrowed);
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Leg, 2, +1, 1.0)).accepted)
        << jog().reason.c_str();
    for (double t = 0.0; t < 30.0 && jog().active; t += 0.1) holdFor(0.1);
    ASSERT_FALSE(jog().active);
    session->advance(0.5);
    const double soft = config.stewart.legMaxM -
                        controller().supervisor().limits().legCommandMarginM -
                        narrowed.jog.legMarginM;
    // Commanded exactly to the soft limit; the encoder within the servo's static error under
    // the load of the platform the leg has tilted (measured 9.6 µm).
    EXPECT_NEAR(jog().commanded[2], soft, 1e-9);
    EXPECT_NEAR(legEncodersM()[2], soft, 2e-5);
    EXPECT_TRUE(contains(jog().reason, "jog stopped at")) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "leg 3 soft limit")) << jog().reason.c_str();
    char value[32];
    std::snprintf(value, sizeof value, "%.5f m", soft);
    EXPECT_TRUE(contains(jog().reason, value)) << jog().reason.c_str() << " / " << value;
    EXPECT_EQ(state(), SupervisorState::Homed);
    const CommandResult r = controller().jog(JogRequest::increment(JogKind::Leg, 2, 0.0001));
    EXPECT_FALSE(r.accepted);
    EXPECT_TRUE(contains(r.reason, "leg 3 soft limit")) << r.reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "soft limit"));
    // Back inside is allowed.
    EXPECT_TRUE(controller().jog(JogRequest::increment(JogKind::Leg, 2, -0.001)).accepted);
}

TEST_F(Jog, OneLegAloneStopsWhereThePlatformReachesItsLimits) {
    // One leg tilts the platform: its cones and task sphere end the jog long before the stroke.
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Leg, 2, +1, 1.0)).accepted);
    for (double t = 0.0; t < 30.0 && jog().active; t += 0.1) holdFor(0.1);
    ASSERT_FALSE(jog().active);
    EXPECT_EQ(state(), SupervisorState::Homed) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "jog stopped at")) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "soft")) << jog().reason.c_str();
    std::printf("[ measured ] %s\n", jog().reason.c_str());
}

TEST_F(Jog, PlatformJogStopsAtTheTaskSphere) {
    ASSERT_TRUE(
        controller().jog(JogRequest::continuous(JogKind::PlatformCartesian, 0, -1, 1.0)).accepted);
    for (double t = 0.0; t < 30.0 && jog().active; t += 0.1) holdFor(0.1);
    ASSERT_FALSE(jog().active);
    EXPECT_TRUE(contains(jog().reason, "task sphere")) << jog().reason.c_str();
    const double soft = config.stewart.taskSphereRadiusM - config.jog.platformMarginM;
    EXPECT_NEAR(-jog().travelM, soft, 1e-5);
    EXPECT_EQ(state(), SupervisorState::Homed);
}

TEST_F(Jog, CableIncrementLeavingTheTensionWindowIsRefused) {
    // A window narrowed to just below the slackest cable's tension now: lengthening that
    // cable by 10 mm slackens it through the soft limit.
    const sim::PlantSnapshot now = truth();
    (void)now;
    Config narrowed = config;
    CabinStatics statics(config);
    Transform cabin = Transform::Identity();
    ASSERT_TRUE(controller().measuredCabin(cabin));
    const StaticsResult r = statics.solve(transformToPose(cabin));
    ASSERT_EQ(r.status, StaticsStatus::Ok);
    int slackest = 0;
    for (int i = 1; i < kCableCount; ++i)
        if (r.cables[i].tensionCabinN < r.cables[slackest].tensionCabinN) slackest = i;
    narrowed.jog.tensionMarginN = r.cables[slackest].tensionCabinN - config.cable.minTensionN - 2.0;
    start(narrowed);
    const auto before = winchEncoders();
    const CommandResult refused =
        controller().jog(JogRequest::increment(JogKind::Cable, slackest, 0.01));
    EXPECT_FALSE(refused.accepted);
    EXPECT_TRUE(contains(refused.reason, "tension")) << refused.reason.c_str();
    EXPECT_TRUE(contains(refused.reason, "soft limit")) << refused.reason.c_str();
    session->advance(1.0);
    EXPECT_EQ(winchEncoders(), before);  // nothing moved
    // Shortening it (more tension) is allowed.
    const CommandResult accepted =
        controller().jog(JogRequest::increment(JogKind::Cable, slackest, -0.001));
    EXPECT_TRUE(accepted.accepted) << accepted.reason.c_str();
}

TEST_F(Jog, AModeChangeCancelsAJog) {
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Leg, 4, +1, 1.0)).accepted);
    holdFor(1.0);
    ASSERT_TRUE(controller().command(OperatorCommand::Disable).accepted);
    EXPECT_FALSE(jog().active);
    EXPECT_TRUE(contains(jog().reason, "cancelled")) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "disable")) << jog().reason.c_str();
    session->advance(0.2);
    EXPECT_FALSE(controller().snapshot().legsCommanded);
    EXPECT_FALSE(controller().jogRenew());
}

TEST_F(Jog, AnEStopCancelsACableJog) {
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Cable, 0, -1, 1.0)).accepted);
    holdFor(1.0);
    ASSERT_TRUE(controller().command(OperatorCommand::EStop).accepted);
    EXPECT_FALSE(jog().active);
    EXPECT_TRUE(contains(jog().reason, "e-stop")) << jog().reason.c_str();
    const auto stopped = winchEncoders();
    session->advance(1.0);
    const auto later = winchEncoders();
    EXPECT_NEAR(static_cast<double>(later[0] - stopped[0]), 0.0, 30.0);  // braking only
}

TEST_F(Jog, AFaultCancelsAJogWithItsReason) {
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Cable, 1, +1, 1.0)).accepted);
    holdFor(0.5);
    sim::FaultSpec spec;
    spec.device = sim::FaultDevice::CableDrives;
    spec.mode = sim::FaultMode::WinchFault;
    spec.channel = 1;
    spec.startS = session->timeS();
    sim::FaultId id{};
    ASSERT_TRUE(session->world().injectFault(spec, id).ok());
    holdFor(0.3);
    EXPECT_EQ(state(), SupervisorState::Fault);
    EXPECT_FALSE(jog().active);
    EXPECT_TRUE(contains(jog().reason, "cancelled")) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "winch 2 drive fault")) << jog().reason.c_str();
}

TEST_F(Jog, AnAlarmStopsAJog) {
    ASSERT_TRUE(controller().jog(JogRequest::continuous(JogKind::Leg, 5, +1, 1.0)).accepted);
    holdFor(1.0);
    sim::FaultSpec spec;
    spec.device = sim::FaultDevice::PoseTracker;
    spec.mode = sim::FaultMode::BeamBreak;
    spec.startS = session->timeS();
    spec.durationS = 0.5;
    sim::FaultId id{};
    ASSERT_TRUE(session->world().injectFault(spec, id).ok());
    const double atFault = legEncodersM()[5];
    holdFor(1.0);  // renewed all along: only the alarm stops it
    EXPECT_FALSE(jog().active);
    EXPECT_EQ(state(), SupervisorState::Homed);  // a warning in Homed
    EXPECT_TRUE(contains(jog().reason, "alarm")) << jog().reason.c_str();
    EXPECT_TRUE(contains(jog().reason, "tracker")) << jog().reason.c_str();
    const double v = config.jog.legMaxSpeedMPerS;
    EXPECT_LE(legEncodersM()[5] - atFault, v * 0.2 + v * v / (2.0 * config.jog.legAccelMPerS2));
}

TEST_F(Jog, InvalidRequestsAreRefusedWithTheReason) {
    const struct {
        JogRequest request;
        const char* part;
    } cases[] = {
        {JogRequest::continuous(JogKind::Leg, 0, +1, std::nan("")), "speed fraction"},
        {JogRequest::continuous(JogKind::Leg, 0, +1, 0.0), "speed fraction"},
        {JogRequest::continuous(JogKind::Leg, 0, +1, 1.5), "speed fraction"},
        {JogRequest::continuous(JogKind::Leg, 0, 0, 0.5), "direction"},
        {JogRequest::continuous(JogKind::Leg, 6, +1, 0.5), "axis 6 out of range"},
        {JogRequest::continuous(JogKind::CabinCartesian, 3, +1, 0.5), "axis 3 out of range"},
        {JogRequest::continuous(JogKind::Cable, -1, +1, 0.5), "out of range"},
        {JogRequest::increment(JogKind::Leg, 0, 0.0), "step"},
        {JogRequest::increment(JogKind::Leg, 0, std::nan("")), "step"},
        {JogRequest::increment(JogKind::Leg, 0, 0.0101), "step 10.1 mm"},
        {JogRequest::increment(JogKind::PlatformCartesian, 0, INFINITY), "step"},
    };
    const Vec6 before = legEncodersM();
    for (const auto& c : cases) {
        const CommandResult r = controller().jog(c.request);
        EXPECT_FALSE(r.accepted) << c.part;
        EXPECT_TRUE(contains(r.reason, c.part)) << r.reason.c_str();
        EXPECT_TRUE(contains(jog().reason, "jog refused"));
    }
    JogRequest unknown = JogRequest::increment(JogKind::Leg, 0, 0.001);
    unknown.kind = static_cast<JogKind>(9);
    EXPECT_FALSE(controller().jog(unknown).accepted);
    session->advance(0.5);
    EXPECT_NEAR((legEncodersM() - before).cwiseAbs().maxCoeff(), 0.0, 2e-6);
}

TEST_F(Jog, JoggingIsRefusedOutsideHomed) {
    ASSERT_TRUE(controller().command(OperatorCommand::Disable).accepted);
    session->advance(0.1);
    const CommandResult r = controller().jog(JogRequest::increment(JogKind::Leg, 0, 0.001));
    EXPECT_FALSE(r.accepted);
    EXPECT_STREQ(r.reason.c_str(),
                 "jog refused: the machine is disabled; jogs are allowed only when homed");
    ASSERT_TRUE(controller().command(OperatorCommand::Enable).accepted);
    session->advance(0.1);
    const CommandResult enabled = controller().jog(JogRequest::increment(JogKind::Cable, 0, 0.001));
    EXPECT_FALSE(enabled.accepted);
    EXPECT_TRUE(contains(enabled.reason, "the machine is enabled")) << enabled.reason.c_str();
}

TEST_F(Jog, CyclesDuringJogsOfEveryKindDoNotAllocate) {
    const JogRequest jogs[] = {JogRequest::continuous(JogKind::CabinCartesian, 1, +1, 1.0),
                               JogRequest::continuous(JogKind::Cable, 3, -1, 1.0),
                               JogRequest::continuous(JogKind::Leg, 1, -1, 1.0),
                               JogRequest::continuous(JogKind::PlatformCartesian, 0, +1, 1.0)};
    for (const JogRequest& request : jogs) {
        const auto t0 = std::chrono::steady_clock::now();
        const CommandResult r = controller().jog(request);  // plans: may allocate
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        std::printf("[ measured ] %s continuous jog request (soft-limit checks): %.1f ms\n",
                    toString(request.kind), ms);
        ASSERT_TRUE(r.accepted) << r.reason.c_str();
        std::size_t allocations = 0;
        for (int k = 0; k < 330; ++k) {
            if (k % 30 == 0) controller().jogRenew();
            session->advanceWorldOnePeriod();
            const std::size_t before = gAllocations;
            controller().cycle();
            allocations += gAllocations - before;
        }
        EXPECT_TRUE(jog().active) << toString(request.kind) << ": " << jog().reason.c_str();
        EXPECT_GT(std::abs(jog().travelM), 0.001) << toString(request.kind);
        EXPECT_EQ(allocations, 0u) << toString(request.kind);
        controller().stopJog("released");
        runOut(3.0, 0.5);
    }
}

TEST(JogWhileTracking, IsRefusedWithTheState) {
    const Config config = loadConfig(test::defaultConfigPath());
    app::ScenarioOptions options;
    options.scenario = app::Scenario::PaperArc;
    app::SimSession session(config, sim::loadSimSettings(test::defaultConfigPath()), options);
    std::string reason;
    ASSERT_TRUE(session.bringUp(reason)) << reason;
    ASSERT_TRUE(session.loadScenarioPath(reason)) << reason;
    const CommandResult ready =
        session.controller().jog(JogRequest::increment(JogKind::Leg, 0, 0.001));
    EXPECT_STREQ(ready.reason.c_str(),
                 "jog refused: the machine is ready; jogs are allowed only when homed");
    ASSERT_TRUE(session.controller().command(OperatorCommand::Start).accepted);
    session.advance(12.0);
    ASSERT_EQ(session.controller().supervisor().state(), SupervisorState::Tracking);
    const CommandResult r =
        session.controller().jog(JogRequest::continuous(JogKind::CabinCartesian, 0, +1, 0.5));
    EXPECT_FALSE(r.accepted);
    EXPECT_STREQ(r.reason.c_str(),
                 "jog refused: the machine is tracking; jogs are allowed only when homed");
    EXPECT_STREQ(session.controller().snapshot().jog.reason.c_str(), r.reason.c_str());
    session.advance(1.0);
    EXPECT_EQ(session.controller().supervisor().state(), SupervisorState::Tracking);
}

}  // namespace
}  // namespace m3
