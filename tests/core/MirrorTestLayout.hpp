#pragma once
// The mirror-symmetric test layout of the statics and macro-kinematics tests (not the default
// machine: see fast50m.yaml), with helpers to build poses.
#include <cmath>
#include <limits>

#include "core/config/Config.hpp"
#include "core/statics/CabinStatics.hpp"

namespace m3::test {

// The 50 m model built in code: towers on a 50 m circle, 21 m high, at azimuth 60k deg; cable
// k's anchor on the 1 m hemisphere at z = 0.30 m (k even) or 0.05 m (k odd), radius
// sqrt(0.25 - z^2), azimuth 60k deg plus 0 (k = 0, 3), -20 (k = 1, 4), +20 (k = 2, 5): mirror
// symmetric about the XZ plane (cable k <-> cable (6 - k) % 6).
inline Config testConfig() {
    Config config;
    const double offsetDeg[kCableCount] = {0.0, -20.0, 20.0, 0.0, -20.0, 20.0};
    for (int k = 0; k < kCableCount; ++k) {
        const double towerAz = degToRad(60.0 * k);
        config.towers.topsM[k] = Vec3(25.0 * std::cos(towerAz), 25.0 * std::sin(towerAz), 21.0);
        const double z = k % 2 == 0 ? 0.30 : 0.05;
        const double r = std::sqrt(0.25 - z * z);
        const double az = degToRad(60.0 * k + offsetDeg[k]);
        config.cabin.anchorsM[k] = Vec3(r * std::cos(az), r * std::sin(az), z);
    }
    return config;
}

// All anchors in the cabin's base plane, radial, with the towers' six-fold symmetry.
inline Vec6 pose(double x, double y, double z, double psiDeg, double phiDeg, double thetaDeg) {
    Vec6 p;
    p << x, y, z, degToRad(psiDeg), degToRad(phiDeg), degToRad(thetaDeg);
    return p;
}

// The planner's job by brute force: the theta (0.02 deg grid) that maximises the smallest
// parabolic tension. With this layout the feasible theta band of a tilted target is narrow.
inline Vec6 evenestPose(const CabinStatics& statics, double x, double y, double z, double psiDeg,
                        double phiDeg) {
    double bestTheta = 0.0;
    double best = -std::numeric_limits<double>::infinity();
    for (double t = -30.0; t <= 30.0; t += 0.02) {
        const StaticsResult r = statics.solveParabolic(pose(x, y, z, psiDeg, phiDeg, t));
        if (r.status != StaticsStatus::Singular && r.minTensionN > best) {
            best = r.minTensionN;
            bestTheta = t;
        }
    }
    return pose(x, y, z, psiDeg, phiDeg, bestTheta);
}

}  // namespace m3::test
