#include "drivers/sim/plant/BeamClearance.hpp"

#include <algorithm>
#include <cmath>

namespace m3::sim {

double segmentDistanceM(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
    // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double kTiny = 1e-18;
    double s = 0.0, t = 0.0;
    if (a <= kTiny && e <= kTiny) return r.norm();
    if (a <= kTiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kTiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

bool cableNearSegment(const Vec3& lowerEndM, const Vec3& upperEndM, double wNPerM,
                      double horizontalN, const Vec3& fromM, const Vec3& toM, double clearanceM) {
    // 16 pieces: the chord of a piece lies within sag/256 of the parabola (under 2 mm for a
    // sag of 0.4 m), inside the clearance's margin.
    constexpr int kPieces = 16;
    const Vec3 chord = upperEndM - lowerEndM;
    const double spanM = std::hypot(chord.x(), chord.y());
    const double sagFactor = horizontalN > 0.0 ? wNPerM * spanM * spanM / (2.0 * horizontalN) : 0.0;
    Vec3 previous = lowerEndM;
    for (int k = 1; k <= kPieces; ++k) {
        const double s = static_cast<double>(k) / kPieces;
        Vec3 point = lowerEndM + s * chord;
        point.z() -= sagFactor * s * (1.0 - s);
        if (segmentDistanceM(previous, point, fromM, toM) < clearanceM) return true;
        previous = point;
    }
    return false;
}

}  // namespace m3::sim
