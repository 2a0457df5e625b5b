#pragma once
// What the cable-robot statics need of the configuration (tower tops, anchors, suspended mass
// and its centre of gravity, cable weight and stiffness, limits), and the geometry of one
// cable for a cabin pose (DESIGN §3.2): anchor p_i = P + R a_i, horizontal unit vector u_i
// from p_i towards the tower top t_i, span l_i (horizontal distance) and rise h_i = t_i.z - p_i.z.
#include <array>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/config/Config.hpp"

namespace m3 {

struct CableRobotModel {
    std::array<Vec3, kCableCount> towerTopsM{};  ///< global frame
    std::array<Vec3, kCableCount> anchorsM{};    ///< cabin frame
    double suspendedMassKg = 0.0;
    double gravityMPerS2 = 0.0;
    Vec3 cogM = Vec3::Zero();  ///< suspended centre of gravity, cabin frame
    CatenaryCable cable{};
    double minTensionN = 0.0;
    double maxTensionN = 0.0;
    double maxConditionNumber = 0.0;

    static CableRobotModel fromConfig(const Config& config);
    double weightN() const { return suspendedMassKg * gravityMPerS2; }
};

struct CableGeometry {
    Vec3 anchorGlobalM = Vec3::Zero();   ///< p_i
    Vec3 leverM = Vec3::Zero();          ///< R a_i: anchor relative to the cabin frame origin
    Vec3 horizontalUnit = Vec3::Zero();  ///< u_i (z = 0)
    double spanM = 0.0;                  ///< l_i
    double riseM = 0.0;                  ///< h_i
    double chordM = 0.0;                 ///< s_i
};

/// Shortest span treated as a cable geometry: below it the cable is vertical and u_i undefined.
constexpr double kMinSpanM = 1e-9;

/// Fills `out`; false when the span is below kMinSpanM or a value is not finite.
bool cableGeometry(const Vec3& positionM, const Mat3& rotation, const Vec3& anchorCabinM,
                   const Vec3& towerTopM, CableGeometry& out);

}  // namespace m3
