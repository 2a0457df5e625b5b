// m3ctl catenary: one elastic catenary (Irvine, DESIGN §3.1). Lower end at the origin, upper
// end at horizontal span --span and rise --rise. Forward with --length (find H, V), inverse
// with --horizontal-tension (find V, L0). --ea and --weight default to the configuration's cable.
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/m3ctl/Command.hpp"
#include "core/catenary/ElasticCatenary.hpp"

namespace m3::cli {
namespace {

struct CatenaryArgs {
    double spanM = 0.0;
    double riseM = 0.0;
    double lengthM = 0.0;
    double horizontalN = 0.0;
    double axialStiffnessN = 0.0;
    double weightNPerM = 0.0;
};

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// Sanity bounds, as wide as the configuration's (towers within 5 km, tensions up to 1e8 N).
constexpr NumberRange kSpanM = positiveUpTo(5000.0);
constexpr NumberRange kRiseM = closedRange(-1000.0, 1000.0);
constexpr NumberRange kLengthM = positiveUpTo(10000.0);
constexpr NumberRange kForceN = positiveUpTo(1e8);
constexpr NumberRange kStiffnessN = positiveUpTo(1e11);
constexpr NumberRange kWeightNPerM = positiveUpTo(1000.0);

void addCatenaryCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<CatenaryArgs>();
    CLI::App* cmd = app.add_subcommand(
        "catenary",
        "elastic catenary of one cable: lower end at the origin, upper end at --span, --rise; "
        "forward (--length: H, V) or inverse (--horizontal-tension: V, L0)");
    cmd->add_option("--span", args->spanM, "horizontal distance between the ends (m)")
        ->required()
        ->check(finiteIn(kSpanM));
    cmd->add_option("--rise", args->riseM, "height of the upper end above the lower end (m)")
        ->required()
        ->check(finiteIn(kRiseM));
    CLI::Option* length =
        cmd->add_option("--length", args->lengthM, "unstretched length L0 (m): forward problem")
            ->check(finiteIn(kLengthM));
    CLI::Option* horizontal =
        cmd->add_option("--horizontal-tension", args->horizontalN,
                        "horizontal tension H (N; a cable can only pull): inverse problem")
            ->check(finiteIn(kForceN));
    CLI::Option* ea = cmd->add_option("--ea", args->axialStiffnessN,
                                      "axial stiffness EA (N); default: the configuration's cable")
                          ->check(finiteIn(kStiffnessN));
    CLI::Option* weight =
        cmd->add_option("--weight", args->weightNPerM,
                        "weight per unstretched metre w (N/m; a weightless cable has no "
                        "catenary); default: the configuration's cable")
            ->check(finiteIn(kWeightNPerM));
    cmd->callback([args, length, horizontal, ea, weight, &context] {
        if ((length->count() > 0) == (horizontal->count() > 0))
            throw UsageError(
                "--length/--horizontal-tension: give exactly one (--length solves for H and V, "
                "--horizontal-tension for V and L0)");
        const double spanM = args->spanM;
        const double riseM = args->riseM;
        CatenaryCable cable;
        if (ea->count() == 0 || weight->count() == 0) {
            const Config& config = context.config();
            cable.axialStiffnessN = config.cable.axialStiffnessN;
            cable.weightNPerM = config.cableWeightNPerM();
        }
        if (ea->count() > 0) cable.axialStiffnessN = args->axialStiffnessN;
        if (weight->count() > 0) cable.weightNPerM = args->weightNPerM;

        if (length->count() > 0) {
            const double lengthM = args->lengthM;
            const CatenarySolution s = solveCatenaryForward(cable, spanM, riseM, lengthM);
            if (s.status == CatenaryStatus::Infeasible)
                throw UsageError("--length: a cable of " + number(lengthM) +
                                 " m cannot reach the " + number(std::hypot(spanM, riseM)) +
                                 " m chord (it would have to stretch more than " +
                                 number(100.0 * kCatenaryMaxStrain) + " %)");
            // Well-formed numbers the solver finds no cable for (extreme ratios): refused.
            if (s.status != CatenaryStatus::Ok)
                throw RefusedError(std::string("catenary: ") + toString(s.status));
            printJson(Json{{"H_N", s.horizontalN},
                           {"V_top_N", s.verticalTopN},
                           {"V_bottom_N", s.verticalBottomN},
                           {"iterations", s.iterations}});
            return;
        }
        const double horizontalN = args->horizontalN;
        const CatenarySolution s = solveCatenaryInverse(cable, spanM, riseM, horizontalN);
        if (s.status == CatenaryStatus::Infeasible) {
            if (horizontalN > kCatenaryMaxStrain * cable.axialStiffnessN)
                throw UsageError("--horizontal-tension: " + number(horizontalN) +
                                 " N would stretch the cable more than " +
                                 number(100.0 * kCatenaryMaxStrain) +
                                 " % (EA = " + number(cable.axialStiffnessN) + " N)");
            throw UsageError("--horizontal-tension: " + number(horizontalN) +
                             " N is too small to span " + number(spanM) +
                             " m: the cable would hang practically without end");
        }
        if (s.status != CatenaryStatus::Ok)
            throw RefusedError(std::string("catenary: ") + toString(s.status));
        printJson(Json{{"V_top_N", s.verticalTopN},
                       {"V_bottom_N", s.verticalBottomN},
                       {"L0_m", s.unstretchedLengthM}});
    });
}

}  // namespace
M3_COMMAND(addCatenaryCommand)
}  // namespace m3::cli
