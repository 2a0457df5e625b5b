#pragma once
// Cabin target from a feed target (DESIGN §3.6): how much of the feed's tilt the cable robot
// takes is a policy (cabinTiltFraction); the platform takes the rest.
#include "core/config/Config.hpp"

namespace m3 {

/// Cabin pose without theta: position and the X-Y-Z Euler angles psi, phi of R =
/// Rx(psi) Ry(phi) Rz(theta). The planner chooses theta; the axis Z2 = R e_z does not depend on
/// it, and neither does the position as long as the platform's home point lies on the cabin
/// axis (see cabinTargetFromFeed).
struct CabinTarget {
    Vec3 positionM = Vec3::Zero();
    double psiRad = 0.0;
    double phiRad = 0.0;
};

/// Cabin axis that takes `cabinTiltFraction` of the feed axis' tilt from the vertical, in the
/// same vertical plane: fraction 1 gives the feed axis, 0 the vertical.
Vec3 cabinAxisForFeed(const Vec3& feedAxis, double cabinTiltFraction);

/// Cabin target carrying the feed at `feedPositionM` with the feed axis `feedAxis` (unit,
/// towards the source). The cabin axis is cabinAxisForFeed(feedAxis, fraction); psi and phi
/// follow from Z2 = (sin phi, -sin psi cos phi, cos psi cos phi) with theta = 0.
/// Position: the platform's home point h = baseOriginInCabinM + homePose translation (cabin
/// frame) is put on the feed: P = p - R(psi, phi, 0) h. Because R(psi, phi, theta) h =
/// R(psi, phi, 0) Rz(theta) h and Rz(theta) h = h when h is on the cabin axis (h_x = h_y = 0,
/// as in the default configuration), P is then the same for every theta; with an off-axis
/// home point the planner must recompute P for its theta. The residual tilt between the cabin
/// axis and the feed axis is left for the platform.
CabinTarget cabinTargetFromFeed(const Vec3& feedPositionM, const Vec3& feedAxis,
                                const StewartConfig& stewart, double cabinTiltFraction);

}  // namespace m3
