#pragma once
// Rigid-body poses and the paper's X-Y-Z Euler convention (DESIGN §2).
#include <Eigen/Geometry>

namespace m3 {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Transform = Eigen::Isometry3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) {
    return deg * kPi / 180.0;
}
constexpr double radToDeg(double rad) {
    return rad * 180.0 / kPi;
}

/// R = Rx(psi) * Ry(phi) * Rz(theta): theta turns the body about its own z axis.
Mat3 rotationXYZ(double psiRad, double phiRad, double thetaRad);

/// Inverse of rotationXYZ, angles (psi, phi, theta) with phi in [-pi/2, pi/2].
Vec3 eulerXYZ(const Mat3& rotation);

/// Pose vector (x, y, z, psi, phi, theta) in metres and radians.
Transform poseToTransform(const Vec6& pose);
Vec6 transformToPose(const Transform& transform);

/// Rotation vector (axis * angle) of a rotation matrix; |result| in [0, pi].
Vec3 rotationVector(const Mat3& rotation);

/// Angle of the rotation that takes a to b, radians.
double rotationAngleBetween(const Mat3& a, const Mat3& b);

/// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
Mat3 skew(const Vec3& v);

}  // namespace m3
