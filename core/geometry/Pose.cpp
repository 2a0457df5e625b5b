#include "core/geometry/Pose.hpp"

#include <algorithm>
#include <cmath>

namespace m3 {

Mat3 rotationXYZ(double psiRad, double phiRad, double thetaRad) {
    return (Eigen::AngleAxisd(psiRad, Vec3::UnitX()) * Eigen::AngleAxisd(phiRad, Vec3::UnitY()) *
            Eigen::AngleAxisd(thetaRad, Vec3::UnitZ()))
        .toRotationMatrix();
}

Vec3 eulerXYZ(const Mat3& r) {
    // R = Rx Ry Rz: r(0,2) = sin(phi), r(1,2) = -sin(psi)cos(phi), r(0,1) = -cos(phi)sin(theta).
    const double sinPhi = std::clamp(r(0, 2), -1.0, 1.0);
    const double phi = std::asin(sinPhi);
    const double psi = std::atan2(-r(1, 2), r(2, 2));
    const double theta = std::atan2(-r(0, 1), r(0, 0));
    return {psi, phi, theta};
}

Transform poseToTransform(const Vec6& pose) {
    Transform t = Transform::Identity();
    t.linear() = rotationXYZ(pose[3], pose[4], pose[5]);
    t.translation() = pose.head<3>();
    return t;
}

Vec6 transformToPose(const Transform& transform) {
    Vec6 pose;
    pose.head<3>() = transform.translation();
    pose.tail<3>() = eulerXYZ(transform.linear());
    return pose;
}

Vec3 rotationVector(const Mat3& rotation) {
    const Eigen::AngleAxisd aa(rotation);
    return aa.axis() * aa.angle();
}

double rotationAngleBetween(const Mat3& a, const Mat3& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Mat3 skew(const Vec3& v) {
    Mat3 s;
    s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return s;
}

}  // namespace m3
