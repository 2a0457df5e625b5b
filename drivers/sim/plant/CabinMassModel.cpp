#include "drivers/sim/plant/CabinMassModel.hpp"

#include <algorithm>

#include "core/stewart/RotationMath.hpp"

namespace m3::sim {

RigidInertia RigidInertia::pointMass(double massKg, const Vec3& positionM) {
    RigidInertia body;
    body.massKg = massKg;
    body.cogM = positionM;
    return body;
}

namespace {
Mat3 parallelAxis(double massKg, const Vec3& d) {
    return massKg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}
}  // namespace

RigidInertia RigidInertia::operator+(const RigidInertia& other) const {
    RigidInertia sum;
    sum.massKg = massKg + other.massKg;
    if (sum.massKg <= 0.0) return sum;
    sum.cogM = (massKg * cogM + other.massKg * other.cogM) / sum.massKg;
    sum.inertiaAboutCogKgM2 = inertiaAboutCogKgM2 + parallelAxis(massKg, cogM - sum.cogM) +
                              other.inertiaAboutCogKgM2 +
                              parallelAxis(other.massKg, other.cogM - sum.cogM);
    return sum;
}

Mat3 RigidInertia::inertiaAbout(const Vec3& pointM) const {
    return inertiaAboutCogKgM2 + parallelAxis(massKg, cogM - pointM);
}

RigidInertia hemisphericalCabinInertia(double massKg, double diameterM, const Vec3& cogM) {
    // Thin hemispherical shell (CoG r/2 above its rim, inertia 2/3 m r^2 about every axis
    // through the sphere's centre) and a floor disc (CoG at z = 0; m r^2/2 about the axis,
    // m r^2/4 about a diameter): the shell's share s puts the CoG at s r/2 = cog.z.
    const double r = 0.5 * diameterM;
    const double shellShare = std::clamp(cogM.z() / (0.5 * r), 0.0, 1.0);
    const double shellKg = shellShare * massKg;
    const double floorKg = massKg - shellKg;
    Mat3 aboutOrigin = Mat3::Zero();
    aboutOrigin.diagonal() << (2.0 / 3.0) * shellKg * r * r + 0.25 * floorKg * r * r,
        (2.0 / 3.0) * shellKg * r * r + 0.25 * floorKg * r * r,
        (2.0 / 3.0) * shellKg * r * r + 0.5 * floorKg * r * r;
    const Vec3 ownCog(0.0, 0.0, shellShare * 0.5 * r);
    RigidInertia body;
    body.massKg = massKg;
    body.cogM = cogM;  // the drawn CoG; the distribution about it is the estimate's
    body.inertiaAboutCogKgM2 = aboutOrigin - parallelAxis(massKg, ownCog);
    return body;
}

Eigen::Matrix<double, 6, 6> spatialInertia(const RigidInertia& body) {
    Eigen::Matrix<double, 6, 6> m;
    const Mat3 c = skew(body.cogM);
    m.block<3, 3>(0, 0) = body.massKg * Mat3::Identity();
    m.block<3, 3>(0, 3) = -body.massKg * c;
    m.block<3, 3>(3, 0) = body.massKg * c;
    m.block<3, 3>(3, 3) = body.inertiaAbout(Vec3::Zero());
    return m;
}

CabinMassModel::CabinMassModel(const PlantParameters& parameters, const StewartGeometry& geometry)
    : baseInCabin_(parameters.baseInCabin) {
    const StewartConfig& stewart = parameters.nominal.stewart;
    StewartConfig lumping = stewart;
    const double nonMovingKg = stewart.totalMassKg - stewart.movingMassKg;
    lumping.legMassKg = std::min(stewart.legMassKg, nonMovingKg / kLegCount);
    moving_ = StewartInertia::fromConfig(lumping, geometry, 0.5);
    const double lowerHalfKg = moving_.legMassAtBaseKg;
    const double upperHalfKg = lumping.legMassKg - lowerHalfKg;
    moving_.legMassAtBaseKg = 0.0;

    RigidInertia rigid = hemisphericalCabinInertia(
        parameters.cabinMassKg, parameters.nominal.cabin.diameterM, parameters.cabinCogM);
    Vec3 legMomentAtHome = Vec3::Zero();  // of both leg halves, cabin frame, platform at home
    const Transform home = poseToTransform(stewart.homePose);
    for (int i = 0; i < kLegCount; ++i) {
        const Vec3 base = baseInCabin_ * geometry.baseJointsM[i];
        rigid = rigid + RigidInertia::pointMass(lowerHalfKg, base);
        legMomentAtHome += lowerHalfKg * base +
                           upperHalfKg * (baseInCabin_ * (home * geometry.platformJointsM[i]));
    }
    const double structureKg = nonMovingKg - kLegCount * lumping.legMassKg;
    if (structureKg > 0.0) {
        const Vec3 structureCog = (nonMovingKg * stewart.fixedCogM - legMomentAtHome) / structureKg;
        rigid = rigid + RigidInertia::pointMass(structureKg, structureCog);
    }
    rigid_ = rigid;
}

RigidInertia CabinMassModel::movingInCabin(const Vec6& platformPose) const {
    return movingInCabin(
        platformPose.head<3>(),
        stewart_detail::rotationFromEuler(platformPose[3], platformPose[4], platformPose[5]));
}

RigidInertia CabinMassModel::movingInCabin(const Vec3& platformPositionM,
                                           const Mat3& platformRotation) const {
    RigidInertia body;
    body.massKg = moving_.massKg;
    body.cogM = baseInCabin_ * (platformPositionM + platformRotation * moving_.cogM);
    const Mat3 rotation = baseInCabin_.linear() * platformRotation;
    body.inertiaAboutCogKgM2 = rotation * moving_.inertiaAboutCogKgM2 * rotation.transpose();
    return body;
}

RigidInertia CabinMassModel::composite(const Vec6& platformPose) const {
    return rigid_ + movingInCabin(platformPose);
}

}  // namespace m3::sim
