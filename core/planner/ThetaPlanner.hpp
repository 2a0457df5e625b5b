#pragma once
// Choosing the cabin's free rotation theta about its own axis (the paper's eq. 2): the theta
// that makes the six cable tensions as even as possible, subject to equilibrium and
// T_min <= F_i <= T_max. Shaped like Ruckig: validated input, update(input, output), a result
// code, timing and iteration counts recorded on every call.
#include <nlopt.hpp>

#include "core/config/Config.hpp"
#include "core/statics/CabinStatics.hpp"

namespace m3 {

enum class ThetaMethod {
    Nlopt,      ///< coarse scan bracket + NLopt derivative-free local search, warm-started
    Enumerate,  ///< the paper's method: every grid point over the configured bounds
};
const char* toString(ThetaMethod method);

enum class ThetaPlanStatus { Ok, InvalidInput, Infeasible };
const char* toString(ThetaPlanStatus status);

struct ThetaPlanInput {
    Vec3 positionM = Vec3::Zero();  ///< cabin frame origin in the global frame
    double psiRad = 0.0;            ///< cabin tilt about X
    double phiRad = 0.0;            ///< cabin tilt about Y
    bool hasSeed = false;           ///< warm start: the previous via point's theta
    double seedThetaRad = 0.0;
    ExternalLoad load;
};

struct ThetaPlanOutput {
    ThetaPlanStatus status = ThetaPlanStatus::InvalidInput;
    const char* reason = "";  ///< static text: why the target was refused
    double thetaRad = 0.0;
    double spreadN = 0.0;  ///< max - min of the cabin-end tensions at thetaRad
    StaticsResult statics{};
    double boundsLoRad = 0.0;  ///< the range that was searched
    double boundsHiRad = 0.0;
    int iterations = 0;   ///< optimiser iterations (NLopt) or grid points (enumeration)
    int evaluations = 0;  ///< statics solves
    double timeUs = 0.0;
    bool usedGlobalFallback = false;
};

class ThetaPlanner {
  public:
    ThetaPlanner(const Config& config, ThetaMethod method);

    ThetaPlanStatus update(const ThetaPlanInput& input, ThetaPlanOutput& output);

    ThetaMethod method() const { return method_; }
    const CabinStatics& statics() const { return statics_; }

    /// Objective of eq. (2) at one theta with a penalty outside the tension limits; exposed
    /// for studies and tests. Returns +inf when the statics have no solution.
    double penalisedSpread(const ThetaPlanInput& input, double thetaRad, StaticsResult& result);

  private:
    struct Search {
        const ThetaPlanInput* input;
        ThetaPlanner* planner;
        StaticsResult last;
        int evaluations;
    };
    static double nloptObjective(unsigned n, const double* x, double* grad, void* data);

    double localSearch(Search& search, double loRad, double hiRad, double startRad,
                       int& iterations);
    double scan(Search& search, double loRad, double hiRad, double stepRad, double& bestValue);

    CabinStatics statics_;
    ThetaMethod method_;
    PlannerConfig limits_;
    double minTensionN_;
    double maxTensionN_;
    nlopt::opt optimiser_;
};

}  // namespace m3
