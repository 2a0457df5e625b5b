// Irvine's elastic catenary (DESIGN §3.1): invariants, round trips, limits against closed forms
// derived by hand, an independent numerical integration of the cable ODE, and error statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/catenary/ElasticCatenary.hpp"

namespace m3 {
namespace {

// The 50 m model's cable: 0.14 kg/m under standard gravity, EA = 8.5 MN.
const CatenaryCable kSteel{0.14 * 9.80665, 8.5e6};

struct Span {
    double spanM, riseM, lengthM;
};

// Slack, moderate and taut cables, rising and falling, short and long.
const Span kCases[] = {
    {25.0, 6.5, 26.0},   {25.0, 6.5, 25.9},    {25.0, 6.5, 25.84}, {24.0, -3.0, 24.5},
    {10.0, 0.0, 10.01},  {40.0, 15.0, 43.0},   {25.0, 6.5, 35.0},  {3.0, 12.0, 12.5},
    {100.0, 30.0, 105.}, {25.0, 6.5, 25.8329},
};

bool allFinite(const CatenarySolution& s) {
    return std::isfinite(s.horizontalN) && std::isfinite(s.verticalTopN) &&
           std::isfinite(s.verticalBottomN) && std::isfinite(s.unstretchedLengthM);
}

// Endpoint of the elastic catenary by quadrature of Irvine's Lagrangian ODE, independent of the
// closed form: with s the unstretched arc length from the lower end, V(s) = Vb + w s,
// T = sqrt(H^2 + V^2), dx/ds = H/T + H/EA, dy/ds = V/T + V/EA. Composite Simpson rule.
struct Point {
    double x, y;
};
Point integrateCable(const CatenaryCable& c, double hN, double vBottomN, double upToS, int steps) {
    const double ds = upToS / steps;
    const auto f = [&](double s) {
        const double v = vBottomN + c.weightNPerM * s;
        const double t = std::hypot(hN, v);
        return Point{hN / t + hN / c.axialStiffnessN, v / t + v / c.axialStiffnessN};
    };
    Point sum{0.0, 0.0};
    for (int k = 0; k <= steps; ++k) {
        const double weight = (k == 0 || k == steps) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        const Point p = f(k * ds);
        sum.x += weight * p.x;
        sum.y += weight * p.y;
    }
    return {sum.x * ds / 3.0, sum.y * ds / 3.0};
}

TEST(ElasticCatenary, VerticalForcesDifferByTheCableWeight) {
    for (const Span& c : kCases) {
        const CatenarySolution s = solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM);
        ASSERT_EQ(s.status, CatenaryStatus::Ok) << c.spanM << " " << c.riseM << " " << c.lengthM;
        EXPECT_GT(s.horizontalN, 0.0);
        EXPECT_NEAR(s.verticalTopN - s.verticalBottomN, kSteel.weightNPerM * c.lengthM,
                    1e-9 * kSteel.weightNPerM * c.lengthM);
        // The upper end is the highest point for h > 0, so its tension is the largest.
        if (c.riseM > 0.0) {
            EXPECT_GT(s.tensionTopN(), s.tensionBottomN());
        }
        // And the solution does reach the far end.
        const CatenaryEndpoint e =
            catenaryEndpoint(kSteel, s.horizontalN, s.verticalTopN, c.lengthM);
        EXPECT_LT(std::abs(e.spanM - c.spanM), kCatenaryToleranceM);
        EXPECT_LT(std::abs(e.riseM - c.riseM), kCatenaryToleranceM);
    }
}

TEST(ElasticCatenary, InverseUndoesForward) {
    for (const Span& c : kCases) {
        const CatenarySolution f = solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM);
        ASSERT_EQ(f.status, CatenaryStatus::Ok);
        const CatenarySolution i = solveCatenaryInverse(kSteel, c.spanM, c.riseM, f.horizontalN);
        ASSERT_EQ(i.status, CatenaryStatus::Ok);
        EXPECT_NEAR(i.unstretchedLengthM, c.lengthM, 1e-9 * c.lengthM);
        EXPECT_NEAR(i.verticalTopN, f.verticalTopN, 1e-7 * f.tensionTopN());
        EXPECT_NEAR(i.verticalBottomN, f.verticalBottomN, 1e-7 * f.tensionTopN());
    }
}

TEST(ElasticCatenary, ForwardUndoesInverse) {
    for (double hN : {5.0, 50.0, 500.0, 5000.0, 50000.0}) {
        const CatenarySolution i = solveCatenaryInverse(kSteel, 25.0, 6.5, hN);
        ASSERT_EQ(i.status, CatenaryStatus::Ok) << hN;
        const CatenarySolution f = solveCatenaryForward(kSteel, 25.0, 6.5, i.unstretchedLengthM);
        ASSERT_EQ(f.status, CatenaryStatus::Ok) << hN;
        EXPECT_NEAR(f.horizontalN, hN, 1e-7 * hN);
    }
}

// Independent derivation: quadrature of the stretched-catenary ODE reproduces the closed form.
TEST(ElasticCatenary, ClosedFormAgreesWithIntegratedOde) {
    const CatenaryCable soft{2.0, 2.0e4};  // a soft cable, so that stretch matters (~1-5 %)
    for (double vTop : {-30.0, 10.0, 60.0, 200.0}) {
        const double hN = 150.0;
        const double lengthM = 30.0;
        const CatenaryEndpoint e = catenaryEndpoint(soft, hN, vTop, lengthM);
        const Point p = integrateCable(soft, hN, vTop - soft.weightNPerM * lengthM, lengthM, 20000);
        EXPECT_NEAR(e.spanM, p.x, 1e-9 * lengthM) << vTop;
        EXPECT_NEAR(e.riseM, p.y, 1e-9 * lengthM) << vTop;
    }
    for (const Span& c : kCases) {
        const CatenarySolution s = solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM);
        ASSERT_EQ(s.status, CatenaryStatus::Ok);
        const Point p = integrateCable(kSteel, s.horizontalN, s.verticalBottomN, c.lengthM, 20000);
        EXPECT_NEAR(p.x, c.spanM, 1e-8 * c.lengthM);
        EXPECT_NEAR(p.y, c.riseM, 1e-8 * c.lengthM);
    }
}

// Inextensible limit (EA -> huge) against the classical catenary y = a cosh(x/a), a = H/w,
// derived by hand: put the vertex at the origin of a local coordinate u. With w = 1 N/m and
// H = 10 N, a = 10 m. Ends at u1 = -5 m (lower) and u2 = 15 m (upper):
//   span l = u2 - u1 = 20 m,  rise h = a (cosh(u2/a) - cosh(u1/a)) = 10 (cosh 1.5 - cosh 0.5),
//   arc length L0 = a (sinh(u2/a) - sinh(u1/a)) = 10 (sinh 1.5 + sinh 0.5) = 26.5037 m,
//   V_top = H sinh(u2/a) = 10 sinh 1.5 = 21.2928 N, V_bottom = H sinh(u1/a) = -10 sinh 0.5 < 0
//   (the vertex lies inside the span).
TEST(ElasticCatenary, InextensibleLimitMatchesClassicalCatenary) {
    const CatenaryCable rigid{1.0, 1e15};
    const double a = 10.0;
    const double spanM = 20.0;
    const double riseM = a * (std::cosh(1.5) - std::cosh(0.5));
    const double lengthM = a * (std::sinh(1.5) + std::sinh(0.5));
    const CatenarySolution s = solveCatenaryForward(rigid, spanM, riseM, lengthM);
    ASSERT_EQ(s.status, CatenaryStatus::Ok);
    EXPECT_NEAR(s.horizontalN, 10.0, 1e-6);
    EXPECT_NEAR(s.verticalTopN, 10.0 * std::sinh(1.5), 1e-6);
    EXPECT_NEAR(s.verticalBottomN, -10.0 * std::sinh(0.5), 1e-6);
    EXPECT_NEAR(s.tensionTopN(), 10.0 * std::cosh(1.5), 1e-6);  // T = H cosh(u/a) = w y

    const CatenarySolution i = solveCatenaryInverse(rigid, spanM, riseM, 10.0);
    ASSERT_EQ(i.status, CatenaryStatus::Ok);
    EXPECT_NEAR(i.unstretchedLengthM, lengthM, 1e-9);

    // Level span by hand: l = 20 m, a = 10 m gives L0 = 2 a sinh(l/2a) = 20 sinh 1 = 23.504 m.
    const CatenarySolution level = solveCatenaryForward(rigid, 20.0, 0.0, 20.0 * std::sinh(1.0));
    ASSERT_EQ(level.status, CatenaryStatus::Ok);
    EXPECT_NEAR(level.horizontalN, 10.0, 1e-6);
    EXPECT_NEAR(level.verticalTopN, 10.0 * std::sinh(1.0), 1e-6);
}

// By symmetry of a level span the lowest point is at mid-span and each end carries half the
// cable's weight: V_top = -V_bottom = w L0 / 2, whatever the stretch.
TEST(ElasticCatenary, LevelSpanCarriesHalfTheWeightAtEachEnd) {
    for (double lengthM : {20.001, 20.1, 21.0, 30.0, 60.0}) {
        for (const CatenaryCable& c : {kSteel, CatenaryCable{3.0, 1e4}}) {
            const CatenarySolution s = solveCatenaryForward(c, 20.0, 0.0, lengthM);
            ASSERT_EQ(s.status, CatenaryStatus::Ok) << lengthM;
            EXPECT_NEAR(s.verticalTopN, 0.5 * c.weightNPerM * lengthM, 1e-9 * s.tensionTopN());
            EXPECT_NEAR(s.verticalBottomN, -0.5 * c.weightNPerM * lengthM, 1e-9 * s.tensionTopN());
        }
    }
}

// Parabolic model for taut cables: mid-span sag w l^2/(8H) and V_top = H h/l + w s/2 (s the
// chord). The catenary's sag exceeds the parabola's by a relative (w l/H)^2/48 (expand
// a (cosh(l/2a) - 1)); stretch lowers the weight per horizontal metre by T/EA.
TEST(ElasticCatenary, TautCableAgreesWithParabola) {
    for (double hN : {300.0, 1000.0, 3000.0}) {
        const double spanM = 25.0;
        const CatenarySolution level = solveCatenaryInverse(kSteel, spanM, 0.0, hN);
        ASSERT_EQ(level.status, CatenaryStatus::Ok);
        // Sag from the integrated profile: find the mid-span point by bisection on s.
        double lo = 0.0;
        double hi = level.unstretchedLengthM;
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            const Point p = integrateCable(kSteel, hN, level.verticalBottomN, mid, 2000);
            (p.x < 0.5 * spanM ? lo : hi) = mid;
        }
        const double sag = -integrateCable(kSteel, hN, level.verticalBottomN, lo, 2000).y;
        const double parabolicSag = kSteel.weightNPerM * spanM * spanM / (8.0 * hN);
        const double epsilon = kSteel.weightNPerM * spanM / hN;
        EXPECT_NEAR(sag / parabolicSag - 1.0, epsilon * epsilon / 48.0,
                    0.1 * epsilon * epsilon / 48.0 + 2.0 * hN / kSteel.axialStiffnessN)
            << hN;

        const double riseM = 6.5;
        const CatenarySolution inclined = solveCatenaryInverse(kSteel, spanM, riseM, hN);
        ASSERT_EQ(inclined.status, CatenaryStatus::Ok);
        const double chord = std::hypot(spanM, riseM);
        const double parabolicV = hN * riseM / spanM + 0.5 * kSteel.weightNPerM * chord;
        // The parabola's error in V is of order epsilon relative to the cable weight w s.
        EXPECT_NEAR(inclined.verticalTopN, parabolicV, epsilon * kSteel.weightNPerM * chord) << hN;
        EXPECT_NEAR(inclined.verticalBottomN, hN * riseM / spanM - 0.5 * kSteel.weightNPerM * chord,
                    epsilon * kSteel.weightNPerM * chord);
    }
}

TEST(ElasticCatenary, PartialDerivativesMatchFiniteDifferences) {
    const CatenaryCable soft{2.0, 5e4};
    struct State {
        double h, v, l0;
    };
    for (const State& s : {State{150.0, 60.0, 30.0}, State{150.0, 10.0, 30.0},
                           State{150.0, -20.0, 30.0}, State{2000.0, 800.0, 26.0}}) {
        const CatenaryEndpoint e = catenaryEndpoint(soft, s.h, s.v, s.l0);
        const auto fd = [&](double dh, double dv, double dl, bool span) {
            const CatenaryEndpoint p = catenaryEndpoint(soft, s.h + dh, s.v + dv, s.l0 + dl);
            const CatenaryEndpoint m = catenaryEndpoint(soft, s.h - dh, s.v - dv, s.l0 - dl);
            const double step = 2.0 * (dh + dv + dl);
            return span ? (p.spanM - m.spanM) / step : (p.riseM - m.riseM) / step;
        };
        const double dF = 1e-4 * s.h;
        const double dL = 1e-6 * s.l0;
        EXPECT_NEAR(e.dSpan_dH, fd(dF, 0, 0, true), 1e-6 * std::abs(e.dSpan_dH) + 1e-12);
        EXPECT_NEAR(e.dSpan_dV, fd(0, dF, 0, true), 1e-6 * std::abs(e.dSpan_dH) + 1e-12);
        EXPECT_NEAR(e.dSpan_dL0, fd(0, 0, dL, true), 1e-6);
        EXPECT_NEAR(e.dRise_dH, fd(dF, 0, 0, false), 1e-6 * std::abs(e.dSpan_dH) + 1e-12);
        EXPECT_NEAR(e.dRise_dV, fd(0, dF, 0, false), 1e-6 * std::abs(e.dRise_dV) + 1e-12);
        EXPECT_NEAR(e.dRise_dL0, fd(0, 0, dL, false), 1e-6);
    }
}

TEST(ElasticCatenary, ConvergesFromPoorWarmStarts) {
    for (const Span& c : kCases) {
        const CatenarySolution ref = solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM);
        ASSERT_EQ(ref.status, CatenaryStatus::Ok);
        struct Start {
            double hScale, v;
        };
        for (const Start& st :
             {Start{1e-4, ref.verticalTopN}, Start{1e4, ref.verticalTopN}, Start{1.0, -1e4},
              Start{1.0, 1e5}, Start{0.01, -50.0}, Start{100.0, 0.0}}) {
            CatenarySolution warm;
            warm.horizontalN = st.hScale * ref.horizontalN;
            warm.verticalTopN = st.v;
            const CatenarySolution s =
                solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM, &warm);
            ASSERT_EQ(s.status, CatenaryStatus::Ok)
                << c.spanM << " " << c.lengthM << " start " << st.hScale << "," << st.v;
            EXPECT_NEAR(s.horizontalN, ref.horizontalN, 1e-7 * ref.horizontalN);
            EXPECT_NEAR(s.verticalTopN, ref.verticalTopN, 1e-7 * ref.tensionTopN());
        }
        // An unusable warm start (H <= 0 or NaN) falls back to the cold start.
        CatenarySolution broken;
        broken.horizontalN = std::numeric_limits<double>::quiet_NaN();
        EXPECT_EQ(solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM, &broken).status,
                  CatenaryStatus::Ok);
        broken.horizontalN = -5.0;
        EXPECT_EQ(solveCatenaryForward(kSteel, c.spanM, c.riseM, c.lengthM, &broken).status,
                  CatenaryStatus::Ok);
    }
}

// A cable at or slightly shorter than its chord is held by stretch alone: T ~ EA (c/L0 - 1).
TEST(ElasticCatenary, TautCableIsHeldByItsStretch) {
    const double spanM = 25.0;
    const double riseM = 6.5;
    const double chord = std::hypot(spanM, riseM);
    for (double shortfall : {1e-3, 3e-3, 1e-2}) {
        const double lengthM = chord * (1.0 - shortfall);
        const CatenarySolution s = solveCatenaryForward(kSteel, spanM, riseM, lengthM);
        ASSERT_EQ(s.status, CatenaryStatus::Ok) << shortfall;
        const double expectedT = kSteel.axialStiffnessN * (chord / lengthM - 1.0);
        EXPECT_NEAR(0.5 * (s.tensionTopN() + s.tensionBottomN()), expectedT, 0.01 * expectedT);
    }
    for (double excess : {0.0, 1e-9, 1e-6, 1e-4}) {
        const CatenarySolution s = solveCatenaryForward(kSteel, spanM, riseM, chord * (1 + excess));
        ASSERT_EQ(s.status, CatenaryStatus::Ok) << excess;
        EXPECT_TRUE(allFinite(s));
        EXPECT_GT(s.horizontalN, 0.0);
    }
}

TEST(ElasticCatenary, SlackAndNearlyVerticalCablesConverge) {
    // Very slack: the lowest point lies inside the span, so the lower end is pulled down.
    const CatenarySolution slack = solveCatenaryForward(kSteel, 25.0, 6.5, 60.0);
    ASSERT_EQ(slack.status, CatenaryStatus::Ok);
    EXPECT_LT(slack.verticalBottomN, 0.0);
    // Nearly vertical: the cable hangs almost straight down from the upper end.
    const CatenarySolution vertical = solveCatenaryForward(kSteel, 1e-4, 10.0, 10.0);
    ASSERT_EQ(vertical.status, CatenaryStatus::Ok);
    EXPECT_GT(vertical.verticalTopN, 0.99 * kSteel.weightNPerM * 10.0);
    const CatenarySolution hanging = solveCatenaryForward(kSteel, 0.01, 10.0, 10.5);
    ASSERT_EQ(hanging.status, CatenaryStatus::Ok);
    EXPECT_LT(hanging.verticalBottomN, 0.0);  // the 0.5 m surplus hangs below the lower end
}

TEST(ElasticCatenary, ImpossibleInputsGetClearStatuses) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const auto forward = [](const CatenaryCable& c, double l, double h, double l0) {
        const CatenarySolution s = solveCatenaryForward(c, l, h, l0);
        EXPECT_TRUE(allFinite(s));
        return s.status;
    };
    EXPECT_EQ(forward(kSteel, nan, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, 25.0, inf, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, 25.0, 6.5, nan), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, 0.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, -25.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, 25.0, 6.5, 0.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward(kSteel, 25.0, 6.5, -26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward({0.0, 8.5e6}, 25.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward({-1.0, 8.5e6}, 25.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward({1.0, 0.0}, 25.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(forward({1.0, nan}, 25.0, 6.5, 26.0), CatenaryStatus::InvalidInput);
    // A cable that cannot reach: 20 % short of its 25.8 m chord.
    EXPECT_EQ(forward(kSteel, 25.0, 6.5, 20.0), CatenaryStatus::Infeasible);

    const auto inverse = [](const CatenaryCable& c, double l, double h, double hN) {
        const CatenarySolution s = solveCatenaryInverse(c, l, h, hN);
        EXPECT_TRUE(allFinite(s));
        return s.status;
    };
    EXPECT_EQ(inverse(kSteel, 25.0, 6.5, 0.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse(kSteel, 25.0, 6.5, -100.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse(kSteel, 25.0, 6.5, nan), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse(kSteel, 0.0, 6.5, 100.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse(kSteel, 25.0, nan, 100.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse({1.0, -1.0}, 25.0, 6.5, 100.0), CatenaryStatus::InvalidInput);
    EXPECT_EQ(inverse(kSteel, 25.0, 6.5, 1e7), CatenaryStatus::Infeasible);   // strain > 10 %
    EXPECT_EQ(inverse(kSteel, 25.0, 6.5, 1e-3), CatenaryStatus::Infeasible);  // absurd sag

    EXPECT_TRUE(std::isnan(catenaryEndpoint(kSteel, 0.0, 10.0, 26.0).spanM));
    EXPECT_STREQ(toString(CatenaryStatus::Infeasible), "infeasible");
}

}  // namespace
}  // namespace m3
