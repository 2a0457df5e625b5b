#pragma once
// Quasi-static equilibrium of the cabin on six sagging cables: the paper's eq. (1), DESIGN §3.2.
//
//   sum_i f_i + m g + f_ext = 0,   sum_i (R a_i) x f_i + (R c) x m g + tau_ext = 0,
//   f_i = H_i u_i + V_i^c e_z  (the pull of cable i on the cabin; V_i^c upward at the cabin end)
//
// Moments are taken about the cabin frame origin P. Two solutions:
// - parabolic: V_i^c ~ H_i h_i/l_i - w s_i/2 makes the system linear, A(theta) H = B(theta);
// - exact: Newton on the elastic catenaries (see solve()).
// Allocation-free; results carry a status, never NaN.
#include <Eigen/Core>
#include <array>

#include "core/config/Config.hpp"
#include "core/statics/CableRobotModel.hpp"

namespace m3 {

/// Wind, the Stewart platform's reaction, etc.: global axes, torque about the cabin frame origin.
struct ExternalLoad {
    Vec3 forceN = Vec3::Zero();
    Vec3 torqueNm = Vec3::Zero();
};

struct CableState {
    double horizontalN = 0.0;     ///< H_i
    double verticalCabinN = 0.0;  ///< V_i^c: upward force of the cable on the cabin (may be < 0)
    /// sqrt(H^2 + V^c^2), the F_i of eq. (2). Signed: negative when H_i < 0, i.e. when the
    /// cable would have to push (only in NegativeTension results).
    double tensionCabinN = 0.0;
    double tensionTowerN = 0.0;  ///< sqrt(H^2 + V_top^2) at the tower top (what the winch holds)
    double unstretchedLengthM = 0.0;  ///< L0_i; 0 when not computed (Singular, NegativeTension)
    double spanM = 0.0;               ///< l_i
    double riseM = 0.0;               ///< h_i = t_i.z - p_i.z
    Vec3 anchorGlobalM = Vec3::Zero();
    Vec3 forceOnCabinN = Vec3::Zero();  ///< f_i
};

enum class StaticsStatus {
    Ok,
    InvalidPose,  ///< non-finite pose or load, or an anchor directly below its tower top
    Singular,     ///< cond(A) above kSingularConditionNumber: no unique tensions
    /// Equilibrium needs some H_i <= 0 (a cable that pushes), or none was found with every
    /// cable taut because one hangs slack (H_i < w l_i). Cables then carry the parabolic
    /// values (signed tensions) and L0 = 0.
    NegativeTension,
    NoConvergence,  ///< the exact catenary Newton did not converge
};
const char* toString(StaticsStatus status);

/// cond(A) beyond which A is treated as numerically singular (far above the planner's limit).
constexpr double kSingularConditionNumber = 1e12;

struct StaticsResult {
    StaticsStatus status = StaticsStatus::InvalidPose;
    std::array<CableState, kCableCount> cables{};
    /// 2-norm condition number of the parabolic A (columns [d_i; (R a_i) x d_i] with
    /// d_i = u_i + (h_i/l_i) e_z, i.e. the chord direction over l_i). Singular value ratio;
    /// DBL_MAX when the smallest singular value is exactly zero.
    double conditionNumber = 0.0;
    /// |sum of forces| and |sum of moments| of the exact catenary equilibrium with these H_i
    /// (for solveParabolic: what the parabolic H_i leave unbalanced on real catenaries).
    double forceResidualN = 0.0;
    double momentResidualNm = 0.0;
    int iterations = 0;  ///< Newton iterations of the exact refinement (0 for parabolic)
    /// Ok, every cabin-end tension within [cable.minTensionN, cable.maxTensionN], and
    /// cond(A) <= planner.maxConditionNumber.
    bool feasible = false;
    /// Smallest and largest cabin-end tension F_i = sqrt(H_i^2 + V_i^c^2) over the six cables
    /// (signed as tensionCabinN). The tower end carries about w h_i more.
    double minTensionN = 0.0;
    double maxTensionN = 0.0;
};

class CabinStatics {
  public:
    /// Copies tower tops, anchors, suspended mass and its centre of gravity
    /// (Config::suspendedCogM()), w, EA and the limits.
    explicit CabinStatics(const Config& config);
    explicit CabinStatics(const CableRobotModel& model);

    /// Parabolic linear system A(theta) H = B(theta) of the pose (x, y, z, psi, phi, theta in
    /// m and rad). Rows: force (3), moment about the cabin frame origin (3). Zeroes a and b
    /// when the pose is invalid.
    void linearSystem(const Vec6& cabinPose, Eigen::Matrix<double, 6, 6>& a, Vec6& b,
                      const ExternalLoad& load = {}) const;

    /// H from the parabolic system; V^c and the tensions from the parabolic formula, L0 from
    /// the inverse catenary at that H (so the length is what the parabolic H implies).
    /// NoConvergence when some H_i is so small that no sensible catenary has it (L0 then 0).
    StaticsResult solveParabolic(const Vec6& cabinPose, const ExternalLoad& load = {}) const;

    /// Parabolic start, then Newton on the exact elastic catenaries with 18 unknowns per pose
    /// (H_i, V_i at the tower top, L0_i) and 18 equations (six of equilibrium, and span and
    /// rise of each catenary). The equilibrium equations are linear in the unknowns, so each
    /// cable's two endpoint equations are eliminated in closed form and every step solves one
    /// 6x6 system. Should that not converge within 10 steps (very slack cables), a damped
    /// Newton on the six H_i alone takes over, with V_i and L0_i from the inverse catenary at
    /// every iterate (robust, about twice the cost). Converges when every endpoint is within
    /// kCatenaryToleranceM and the equilibrium residual is below 1e-10 m g (force) and
    /// 1e-10 m g x 1 m (moment). `iterations` counts the steps of both. A parabolic H_i <= 0
    /// gives NegativeTension at once unless every such H_i lies within w l_i of zero (a slack
    /// cable, where the parabola means nothing): then the robust Newton decides.
    StaticsResult solve(const Vec6& cabinPose, const ExternalLoad& load = {}) const;

    const CableRobotModel& model() const { return model_; }

  private:
    struct Geometry {
        std::array<CableGeometry, kCableCount> cables;
        Mat3 rotation;
        Vec3 cogLeverM;  ///< R c
    };
    struct CableUnknowns {
        std::array<double, kCableCount> h{};
        std::array<double, kCableCount> vTop{};    ///< V_i at the tower top
        std::array<double, kCableCount> length{};  ///< L0_i
    };
    bool geometry(const Vec6& cabinPose, Geometry& out) const;
    bool equilibriumReached(const Vec6& residual) const;
    bool newtonAllUnknowns(const Geometry& g, const ExternalLoad& load, const Vec6& startH,
                           CableUnknowns& x, int& iterations, Vec6& residual) const;
    /// V, L0 from the inverse catenary at x.h, beta_i = dV^c_i/dH_i, and the residual.
    bool catenariesAt(const Geometry& g, const ExternalLoad& load, CableUnknowns& x,
                      std::array<double, kCableCount>& beta, Vec6& residual) const;
    bool newtonOnTensions(const Geometry& g, const ExternalLoad& load, const Vec6& startH,
                          CableUnknowns& x, int& iterations, Vec6& residual) const;
    void assemble(const Geometry& g, const ExternalLoad& load, Eigen::Matrix<double, 6, 6>& a,
                  Vec6& b) const;
    /// Parabolic H and cond(A); returns Ok, Singular or NegativeTension.
    StaticsStatus parabolicTensions(const Geometry& g, const ExternalLoad& load, Vec6& h,
                                    double& conditionNumber) const;
    /// Equilibrium residual (force; moment) for cable pulls H_i u_i + vCabin_i e_z.
    Vec6 equilibriumResidual(const Geometry& g, const ExternalLoad& load,
                             const std::array<double, kCableCount>& h,
                             const std::array<double, kCableCount>& vCabin) const;
    void finish(StaticsResult& result) const;
    void fillGeometry(const Geometry& g, StaticsResult& result) const;
    void fillNegativeTension(const Geometry& g, const Vec6& h, StaticsResult& result) const;

    CableRobotModel model_;
};

}  // namespace m3
