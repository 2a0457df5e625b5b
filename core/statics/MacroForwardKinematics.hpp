#pragma once
// Macro forward kinematics: the equilibrium pose of the cabin hanging on six elastic catenaries
// of given unstretched lengths (the inverse of CabinStatics::solve, which gives the lengths of
// a pose). Unknowns: the pose (6) and each cable's H_i, V_i (12); equations: equilibrium (6)
// and each catenary's span and rise (12). At every pose iterate the catenaries are solved
// exactly (forward, warm-started), so Newton runs on the six equilibrium equations with the
// cable forces' pose derivatives from the implicit function theorem. Pose steps are taken as
// a translation and a rotation vector in the global frame. Allocation-free.
#include <array>

#include "core/config/Config.hpp"
#include "core/statics/CabinStatics.hpp"

namespace m3 {

struct MacroFkResult {
    StaticsStatus status = StaticsStatus::InvalidPose;
    Vec6 cabinPose = Vec6::Zero();  ///< x, y, z, psi, phi, theta (m, rad)
    std::array<CableState, kCableCount> cables{};
    int iterations = 0;
    /// sqrt(|force residual|^2 + |moment residual / 1 m|^2), newtons, at cabinPose.
    double residual = 0.0;
};

class MacroForwardKinematics {
  public:
    explicit MacroForwardKinematics(const Config& config);
    explicit MacroForwardKinematics(const CableRobotModel& model);

    /// Converges when the residual is below 1e-10 of the suspended weight (or Newton stalls
    /// below 1e-7 of it, the force noise of catenaries solved to 1e-10 m). InvalidPose for
    /// non-finite or non-positive inputs or a seed where a cable cannot reach its tower;
    /// NoConvergence otherwise (cabinPose then holds the last iterate).
    MacroFkResult solve(const std::array<double, kCableCount>& unstretchedLengthsM,
                        const Vec6& seedPose, const ExternalLoad& load = {}) const;

  private:
    CableRobotModel model_;
};

}  // namespace m3
