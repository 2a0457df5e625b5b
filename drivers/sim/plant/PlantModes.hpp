#pragma once
// Small-motion modes of the cabin on its cables about the plant's current (rest) state:
// K = -dW/dx by central finite differences of the static wrench W (cables without damping,
// gravity, the platform's weight, the wind's drag at rest), x = (translation of the cabin
// origin, small rotation vector), both global; M = the composite spatial inertia about the
// cabin origin; then the generalised eigenproblem K phi = omega^2 M phi. At an equilibrium K
// is symmetric (the Hessian of the potential energy); `asymmetry` reports how far it is.
// Damping: the chord dashpots and the angular dashpot as a viscous matrix C (chord rate of
// cable i = -e_i . (v + omega x r_i), e_i the unit chord towards the tower), and each mode's
// damping ratio phi^T C phi / (2 omega) (modal, ignoring the coupling C puts between modes).
#include "drivers/sim/plant/Plant.hpp"

namespace m3::sim {

struct PlantModes {
    bool ok = false;
    Mat6 stiffness = Mat6::Zero();  ///< N/m, N, N m/rad blocks
    Mat6 mass = Mat6::Zero();
    Vec6 frequenciesHz = Vec6::Zero();  ///< ascending
    /// Columns: mode shapes, M-orthonormal (phi_i^T M phi_j = delta_ij).
    Mat6 shapes = Mat6::Zero();
    Mat6 damping = Mat6::Zero();
    Vec6 dampingRatios = Vec6::Zero();
    /// |K - K^T| / |K| (Frobenius).
    double asymmetry = 0.0;
};

PlantModes linearisePlant(const Plant& plant, double deltaM = 1e-6, double deltaRad = 1e-6);

}  // namespace m3::sim
