#pragma once
// Mass and inertia of everything the cables carry, split the way the plant moves it:
// - the rigid body: the cabin (its drawn mass and centre of gravity; inertia ESTIMATED as a
//   thin hemispherical shell of the cabin's radius plus a floor disc at the bottom face, the
//   mass split between them so that the centre of gravity comes out at its height, the whole
//   then moved to the drawn CoG), the Stewart platform's fixed structure (a point mass) and
//   the lower half of each leg (a point mass at its base joint);
// - the moving body: the feed platform with the feed and the upper half of each leg, as the
//   core's StewartInertia lumps them (fraction 0.5), placed by the platform's pose.
// The fixed structure's mass is totalMass - movingMass - 6 legMass, its centre of gravity
// chosen so that with the platform at home the whole is exactly Config::suspendedMassKg()
// and suspendedCogM() (whose "fixed part" is everything but the moving body, legs included).
// Should totalMass - movingMass be less than the six legs, the legs are counted with
// (totalMass - movingMass) / 6 each and the structure with nothing.
#include "core/stewart/StewartDynamics.hpp"
#include "drivers/sim/plant/PlantParameters.hpp"

namespace m3::sim {

/// Mass, centre of gravity and inertia about it, in one frame.
struct RigidInertia {
    double massKg = 0.0;
    Vec3 cogM = Vec3::Zero();
    Mat3 inertiaAboutCogKgM2 = Mat3::Zero();

    static RigidInertia pointMass(double massKg, const Vec3& positionM);
    /// Two bodies as one (parallel-axis theorem).
    RigidInertia operator+(const RigidInertia& other) const;
    /// Inertia about `pointM` (same frame).
    Mat3 inertiaAbout(const Vec3& pointM) const;
};

/// The estimate described above for a hemispherical cabin (floor at z = 0, dome up).
RigidInertia hemisphericalCabinInertia(double massKg, double diameterM, const Vec3& cogM);

/// 6x6 spatial inertia about the frame origin: [m I, -m [c]x; m [c]x, I_origin], so that
/// [force; moment about origin] = M [a_origin; alpha] + bias terms.
Eigen::Matrix<double, 6, 6> spatialInertia(const RigidInertia& body);

class CabinMassModel {
  public:
    CabinMassModel() = default;
    CabinMassModel(const PlantParameters& parameters, const StewartGeometry& geometry);

    /// Cabin + fixed structure + lower leg halves, cabin frame.
    const RigidInertia& rigid() const { return rigid_; }
    /// Moving body for the core's inverse dynamics (legMassAtBaseKg = 0: that mass is in
    /// rigid()), platform frame.
    const StewartInertia& moving() const { return moving_; }
    /// The moving body at platform pose `platformPose` (in the base frame), cabin frame.
    RigidInertia movingInCabin(const Vec6& platformPose) const;
    /// Same, from the platform's position and rotation in the base frame.
    RigidInertia movingInCabin(const Vec3& platformPositionM, const Mat3& platformRotation) const;
    /// rigid() + movingInCabin(platformPose).
    RigidInertia composite(const Vec6& platformPose) const;
    /// The true base frame in the cabin frame (PlantParameters::baseInCabin).
    const Transform& baseInCabin() const { return baseInCabin_; }

  private:
    RigidInertia rigid_;
    StewartInertia moving_;
    Transform baseInCabin_ = Transform::Identity();
};

}  // namespace m3::sim
