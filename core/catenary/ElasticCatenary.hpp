#pragma once
// Irvine's elastic catenary for one cable (DESIGN §3.1): a cable of unstretched length L0,
// weight w per unstretched metre and axial stiffness EA hangs between its lower end at the
// origin and its upper end at horizontal span l > 0 and rise h (h < 0: the "upper" end is
// the lower one; the formulas hold unchanged). H is the (constant) horizontal tension, V the
// vertical force at the upper end; the vertical force at the lower end is V - w*L0.
//
//   l = H*L0/EA + (H/w)*[asinh(V/H) - asinh((V - w*L0)/H)]
//   h = (1/w)*[sqrt(H^2 + V^2) - sqrt(H^2 + (V - w*L0)^2)] + (V*L0 - w*L0^2/2)/EA
//
// Both solvers are allocation-free and return a status instead of throwing.

namespace m3 {

struct CatenaryCable {
    double weightNPerM = 0.0;      ///< w: weight per unstretched metre
    double axialStiffnessN = 0.0;  ///< EA
};

enum class CatenaryStatus {
    Ok,
    InvalidInput,   ///< non-finite value, span <= 0, w <= 0, EA <= 0, L0 <= 0 or H <= 0
    Infeasible,     ///< no physical cable state: see kCatenaryMaxStrain and the solvers' notes
    NoConvergence,  ///< the Newton iteration did not reach the tolerance
};
const char* toString(CatenaryStatus status);

/// Elastic strain the linear model is trusted to (10 %: about five times the breaking
/// strain of steel wire rope). A cable whose unstretched length would have to stretch more
/// than this to reach its chord "cannot reach" and is reported Infeasible; likewise an
/// inverse solve with H > kCatenaryMaxStrain * EA.
constexpr double kCatenaryMaxStrain = 0.1;

/// Endpoint tolerance of both solvers: |span residual| and |rise residual| below this.
constexpr double kCatenaryToleranceM = 1e-10;

struct CatenarySolution {
    CatenaryStatus status = CatenaryStatus::InvalidInput;
    double horizontalN = 0.0;      ///< H > 0
    double verticalTopN = 0.0;     ///< V at the upper (far) end: upward force the cable needs there
    double verticalBottomN = 0.0;  ///< V - w*L0 at the lower (cabin) end; negative when the
                                   ///< lowest point of the cable lies inside the span
    double unstretchedLengthM = 0.0;
    int iterations = 0;  ///< Newton iterations taken
    double tensionTopN() const;
    double tensionBottomN() const;
};

/// Endpoint position of the upper end and its partial derivatives. Requires H > 0, w > 0,
/// EA > 0, L0 > 0 (otherwise every member is NaN). The 2x2 Jacobian in (H, V) is symmetric.
struct CatenaryEndpoint {
    double spanM = 0.0;
    double riseM = 0.0;
    double dSpan_dH = 0.0;
    double dSpan_dV = 0.0;
    double dSpan_dL0 = 0.0;
    double dRise_dH = 0.0;
    double dRise_dV = 0.0;
    double dRise_dL0 = 0.0;
};
CatenaryEndpoint catenaryEndpoint(const CatenaryCable& cable, double horizontalN,
                                  double verticalTopN, double unstretchedLengthM);

/// Forward problem: given L0 and the end points, find H and V. Damped 2x2 Newton that keeps
/// H > 0, started from `warmStart` when it holds a usable state (finite H > 0, finite V; its
/// status is ignored), else - or when the warm start leads nowhere - from the Peyrot-Goulois
/// guess (with a stretch-based guess for taut cables). Infeasible when L0 * (1 +
/// kCatenaryMaxStrain) cannot reach the chord. `iterations` counts every Newton step taken.
CatenarySolution solveCatenaryForward(const CatenaryCable& cable, double spanM, double riseM,
                                      double unstretchedLengthM,
                                      const CatenarySolution* warmStart = nullptr);

/// Inverse problem: given H and the end points, find V and L0. Starts from the closed-form
/// inextensible catenary and corrects for stretch by a 2x2 Newton in (V, L0). Infeasible when
/// H exceeds kCatenaryMaxStrain * EA or the cable would hang absurdly slack (w*l/(2H) > 300,
/// i.e. L0 more than ~1e130 times H/w, where sinh overflows).
CatenarySolution solveCatenaryInverse(const CatenaryCable& cable, double spanM, double riseM,
                                      double horizontalN);

}  // namespace m3
