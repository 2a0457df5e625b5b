// The legs' positioning move: from where they are to the target on the minimum-jerk law, at
// rest and without acceleration at both ends, within the speed and acceleration given.
#include <gtest/gtest.h>

#include <cmath>

#include "core/runtime/PositioningMove.hpp"

namespace m3 {
namespace {

TEST(PositioningMove, StartsAndEndsAtRestWithinItsLimits) {
    Vec6 from;
    from << 0.52, 0.50, 0.48, 0.55, 0.45, 0.51;
    const Vec6 to = Vec6::Constant(0.5);
    const double vMax = 0.02;
    const double aMax = 0.02;
    PositioningMove move;
    move.plan(from, to, vMax, aMax, 10.0);
    ASSERT_TRUE(move.active());
    // The largest travel (0.05 m) sets the duration: speed-bound here (1.875 x 0.05 / 0.02).
    EXPECT_NEAR(move.durationS(), 1.875 * 0.05 / vMax, 1e-12);
    EXPECT_EQ(move.sample(9.0), from);
    EXPECT_EQ(move.sample(10.0), from);
    EXPECT_LT((move.sample(10.0 + move.durationS()) - to).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_TRUE(move.finished(10.0 + move.durationS()));
    EXPECT_FALSE(move.finished(10.0 + 0.5 * move.durationS()));
    const double dt = 1e-3;
    double peakSpeed = 0.0;
    double peakAccel = 0.0;
    for (double t = 10.0; t <= 10.0 + move.durationS(); t += dt) {
        const Vec6 v = (move.sample(t + dt) - move.sample(t - dt)) / (2.0 * dt);
        const Vec6 a =
            (move.sample(t + dt) - 2.0 * move.sample(t) + move.sample(t - dt)) / (dt * dt);
        peakSpeed = std::max(peakSpeed, v.cwiseAbs().maxCoeff());
        peakAccel = std::max(peakAccel, a.cwiseAbs().maxCoeff());
    }
    EXPECT_NEAR(peakSpeed, vMax, 1e-6);
    EXPECT_LE(peakAccel, aMax);
    // At rest and without acceleration at the ends: one millisecond in, it has barely moved.
    EXPECT_LT((move.sample(10.001) - from).cwiseAbs().maxCoeff(), 1e-9);
    // Every leg is on the same law: halfway in time, halfway in length.
    EXPECT_LT(
        (move.sample(10.0 + 0.5 * move.durationS()) - 0.5 * (from + to)).cwiseAbs().maxCoeff(),
        1e-15);
}

TEST(PositioningMove, ShortMovesAreBoundByAcceleration) {
    const Vec6 from = Vec6::Constant(0.5);
    Vec6 to = from;
    to[3] += 0.001;
    PositioningMove move;
    move.plan(from, to, 0.02, 0.02, 0.0);
    EXPECT_NEAR(move.durationS(), std::sqrt(10.0 / std::sqrt(3.0) * 0.001 / 0.02), 1e-12);
    // Its peak acceleration is the limit, its peak speed below the limit.
    const double dt = 1e-4;
    double peakSpeed = 0.0;
    double peakAccel = 0.0;
    for (double t = 0.0; t <= move.durationS(); t += dt) {
        peakSpeed = std::max(
            peakSpeed, std::abs(move.sample(t + dt)[3] - move.sample(t - dt)[3]) / (2.0 * dt));
        peakAccel = std::max(peakAccel, std::abs(move.sample(t + dt)[3] - 2.0 * move.sample(t)[3] +
                                                 move.sample(t - dt)[3]) /
                                            (dt * dt));
    }
    EXPECT_NEAR(peakAccel, 0.02, 2e-5);
    EXPECT_LT(peakSpeed, 0.02);
    move.clear();
    EXPECT_FALSE(move.active());
}

TEST(PositioningMove, NotFiniteTargetsAreNotMoves) {
    PositioningMove move;
    Vec6 to = Vec6::Constant(0.5);
    to[2] = std::nan("");
    move.plan(Vec6::Constant(0.5), to, 0.02, 0.02, 0.0);
    EXPECT_FALSE(move.active());
}

}  // namespace
}  // namespace m3
