#pragma once
// Inline rotation helpers for the Stewart hot path (header-only so they inline into the loops).
#include <cmath>

#include "core/geometry/Pose.hpp"

namespace m3::stewart_detail {

/// Rx(psi) Ry(phi) Rz(theta), the same matrix as rotationXYZ, written out with one sin/cos each.
inline Mat3 rotationFromEuler(double psi, double phi, double theta) {
    const double sa = std::sin(psi), ca = std::cos(psi);
    const double sb = std::sin(phi), cb = std::cos(phi);
    const double sc = std::sin(theta), cc = std::cos(theta);
    Mat3 r;
    r << cb * cc, -cb * sc, sb,                                     //
        sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb,  //
        -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb;
    return r;
}

/// Rotation matrix of the rotation vector w (Rodrigues), exp(skew(w)).
inline Mat3 expRotation(const Vec3& w) {
    const double angleSquared = w.squaredNorm();
    const Mat3 k = skew(w);
    double a = 1.0;  // sin(t)/t
    double b = 0.5;  // (1 - cos(t))/t^2
    if (angleSquared > 1e-16) {
        const double angle = std::sqrt(angleSquared);
        a = std::sin(angle) / angle;
        b = (1.0 - std::cos(angle)) / angleSquared;
    } else {
        a = 1.0 - angleSquared / 6.0;
        b = 0.5 - angleSquared / 24.0;
    }
    return Mat3::Identity() + a * k + b * k * k;
}

}  // namespace m3::stewart_detail
