#include "core/feed/FeedOrientation.hpp"

namespace m3 {

Mat3 feedRotation(const Mat3& cabinRotation, const Vec3& feedPositionM,
                  const Vec3& reflectorCentreM) {
    const Vec3 z = (reflectorCentreM - feedPositionM).normalized();
    const Vec3 cabinY = cabinRotation.col(1);
    const Vec3 x = cabinY.cross(z).normalized();
    Mat3 rotation;
    rotation.col(0) = x;
    rotation.col(1) = z.cross(x);
    rotation.col(2) = z;
    return rotation;
}

Vec6 platformPoseLocal(const Transform& cabinPose, const Transform& baseInCabin,
                       const Transform& feedPose) {
    return transformToPose((cabinPose * baseInCabin).inverse(Eigen::Isometry) * feedPose);
}

}  // namespace m3
