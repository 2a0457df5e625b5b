#pragma once
// Inverse and forward position kinematics and the leg Jacobian of the Stewart platform
// (DESIGN §3.4). Hot path: no allocation, result codes instead of exceptions.
//
// Pose: the platform frame in the base (local) frame, (x, y, z, psi, phi, theta) in m and rad,
// R = Rx(psi) Ry(phi) Rz(theta) as in Pose.hpp. Leg i runs from base joint b_i to platform joint
// q_i = t + R p_i; its length is |q_i - b_i| (joint to joint) and its unit vector
// n_i = (q_i - b_i) / |q_i - b_i| points from the base to the platform.
#include <Eigen/Core>

#include "core/stewart/StewartGeometry.hpp"

namespace m3 {

using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Six joint-to-joint leg lengths (m) at `pose`.
Vec6 inverseKinematics(const StewartGeometry& geometry, const Vec6& pose);

/// Leg Jacobian at `pose`: row i = [n_i^T, ((R p_i) x n_i)^T], so that
/// dL = J * [v; omega], with v the velocity of the platform-frame origin and omega the angular
/// velocity, both in the base frame (omega is NOT the rate of the Euler angles).
/// The transpose maps leg forces to the wrench on the platform: J^T tau = [force; moment about
/// the platform origin], both in the base frame.
Mat6 legJacobian(const StewartGeometry& geometry, const Vec6& pose);

struct StewartFkResult {
    enum class Status { Ok, NoConvergence, InvalidInput };
    Status status = Status::InvalidInput;
    Vec6 pose = Vec6::Zero();  ///< last iterate (the solution when Ok)
    int iterations = 0;        ///< Newton steps taken (0 when the seed already fits)
    double residualM = 0.0;    ///< max_i |L_i(pose) - L_i| at `pose`
};

/// Newton's method on the six leg lengths. The orientation increment delta-omega from the
/// Jacobian above is applied as a rotation, R <- exp(delta-omega) R, which is exactly what the
/// Jacobian linearises, so convergence is quadratic (2-3 steps from a nearby seed).
/// Converged when every leg's length error is <= toleranceM. InvalidInput for non-finite or
/// non-positive lengths, a non-finite seed, toleranceM <= 0 or maxIterations < 0;
/// NoConvergence when maxIterations steps do not reach the tolerance or the Jacobian is singular.
StewartFkResult forwardKinematics(const StewartGeometry& geometry, const Vec6& legLengthsM,
                                  const Vec6& seedPose, double toleranceM = 1e-12,
                                  int maxIterations = 20);

}  // namespace m3
