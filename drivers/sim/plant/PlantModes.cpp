#include "drivers/sim/plant/PlantModes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/stewart/RotationMath.hpp"

namespace m3::sim {

PlantModes linearisePlant(const Plant& plant, double deltaM, double deltaRad) {
    PlantModes modes;
    const Vec3& p = plant.cabinPositionM();
    const Mat3& r = plant.cabinRotation();
    for (int j = 0; j < 6; ++j) {
        Vec3 dp = Vec3::Zero(), dr = Vec3::Zero();
        const double delta = j < 3 ? deltaM : deltaRad;
        (j < 3 ? dp : dr)[j % 3] = delta;
        const Vec6 plus = plant.staticWrench(p + dp, stewart_detail::expRotation(dr) * r);
        const Vec6 minus = plant.staticWrench(p - dp, stewart_detail::expRotation(-dr) * r);
        modes.stiffness.col(j) = -(plus - minus) / (2.0 * delta);
    }
    if (!modes.stiffness.allFinite()) return modes;
    modes.mass = plant.massMatrix();
    modes.asymmetry =
        (modes.stiffness - modes.stiffness.transpose()).norm() / modes.stiffness.norm();
    const Mat6 symmetric = 0.5 * (modes.stiffness + modes.stiffness.transpose());
    const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> solver(symmetric, modes.mass);
    if (solver.info() != Eigen::Success) return modes;
    for (int i = 0; i < 6; ++i)
        modes.frequenciesHz[i] =
            std::sqrt(std::max(solver.eigenvalues()[i], 0.0)) / (2.0 * 3.14159265358979323846);
    modes.shapes = solver.eigenvectors();
    const CableSet& cables = plant.cables();
    for (int i = 0; i < kCableCount; ++i) {
        const Vec3 anchor = cables.sample(i).anchorGlobalM;
        const Vec3 chord = (cables.towerTopM(i) - anchor).normalized();
        Vec6 row;  // d(chord)/dt = -row . [v; omega]
        row << chord, (anchor - p).cross(chord);
        modes.damping += cables.chordDampingNsPerM() * row * row.transpose();
    }
    modes.damping.bottomRightCorner<3, 3>() += plant.angularDampingNmsPerRad() * Mat3::Identity();
    for (int i = 0; i < 6; ++i) {
        const double omega = 2.0 * 3.14159265358979323846 * modes.frequenciesHz[i];
        const Vec6 shape = modes.shapes.col(i);
        modes.dampingRatios[i] =
            omega > 0.0 ? shape.dot(modes.damping * shape) / (2.0 * omega) : 0.0;
    }
    modes.ok = solver.eigenvalues().minCoeff() > 0.0;
    return modes;
}

}  // namespace m3::sim
