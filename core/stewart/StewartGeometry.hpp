#pragma once
// Joint layout of the Stewart platform (DESIGN §3.4) and the limits its checks need.
//
// Reading of the paper's "87°" and "31°": base joints 33° apart within a pair (87° between
// the pairs), platform joints 31° apart within a pair. Base pair k (k = 0, 1, 2) is centred at
// basePairAzimuthDeg + 120k, platform pair k at basePairAzimuthDeg + 60 + 120k. Leg numbering:
// leg 2k joins the base joint at (centre_k - baseSeparation/2) to the nearest platform joint of
// the neighbouring pair k-1 (at centre_k - 60 + platformSeparation/2); leg 2k+1 joins the base
// joint at (centre_k + baseSeparation/2) to the platform joint at (centre_k + 60 -
// platformSeparation/2). So legs 2k and 2k+1 mirror each other about the plane through the
// axis and base pair k's centre, and the legs are not radial.
#include <array>

#include "core/config/Config.hpp"

namespace m3 {

struct StewartGeometry {
    std::array<Vec3, kLegCount> baseJointsM{};      ///< base (universal) joints, base frame
    std::array<Vec3, kLegCount> platformJointsM{};  ///< platform (spherical) joints, platform frame
    double legMinM = 0.0;                           ///< joint to joint, fully retracted
    double legMaxM = 0.0;                           ///< joint to joint, fully extended
    Vec6 homePose = Vec6::Zero();                   ///< platform in the base frame at home (m, rad)
    /// Unit leg directions (base joint -> platform joint) at home: in the base frame, for the
    /// base joint's cone, and in the platform frame, for the platform joint's cone.
    std::array<Vec3, kLegCount> homeLegDirectionsInBase{};
    std::array<Vec3, kLegCount> homeLegDirectionsInPlatform{};
    double maxJointAngleRad = 0.0;   ///< cone half-angle of both joints about the home direction
    double taskSphereRadiusM = 0.0;  ///< platform origin within this of its home position
    double legMaxSpeedMPerS = 0.0;
    double legMaxAccelMPerS2 = 0.0;

    /// Builds the layout from a configuration whose derived fields are filled in
    /// (see deriveStewartGeometry), with its calibration's joint corrections added.
    static StewartGeometry fromConfig(const StewartConfig& config);
};

/// Fills the derived fields of the configuration: legMinM = actuatorBasicLengthM + strokeM and
/// legMaxM = legMinM + strokeM when they are zero (not given), and baseJointZM such that at the
/// home pose the legs sit at mid-stroke, (legMinM + legMaxM) / 2. With a home pose that keeps
/// the six-fold-symmetric legs equal (no home tilt, platform on the axis) every leg is exactly
/// at mid-stroke; otherwise baseJointZM is the mean of the six per-leg heights.
/// Throws std::invalid_argument when the layout cannot reach mid-stroke (a leg's horizontal
/// span longer than the mid-stroke length) or a parameter is not positive/finite.
void deriveStewartGeometry(StewartConfig& config);

}  // namespace m3
