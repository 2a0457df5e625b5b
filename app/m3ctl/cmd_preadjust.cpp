// m3ctl preadjust: the paper's trapezoidal preadjustment, eqs. (6)-(10), sampled.
#include <algorithm>
#include <cmath>
#include <memory>

#include "app/m3ctl/Command.hpp"
#include "core/preadjust/PreadjustProfile.hpp"

namespace m3::cli {
namespace {

struct PreadjustArgs {
    std::string from;
    std::string to;
    double durationS = 0.0;
    double lambda1 = 0.5;
    double lambda2 = 0.5;
    double dtS = 0.0;
    std::string shape = "trapezoid";
};

constexpr double kMaxSamples = 1e6;
constexpr double kMaxDurationS = 1e6;  // eleven days: longer than any move

/// P0,R0 in their own units: any finite numbers (a difference that overflows is refused with
/// the result, exit code 4).
const std::vector<NumberRange> kSixVector(6, anyFinite());
const std::vector<std::string> kSixNames{"p1", "p2", "p3", "r1", "r2", "r3"};

Vec6 sixVector(const std::string& text, const char* name) {
    const std::vector<double> v = parseNumberList(text, 6, name, kSixVector);
    Vec6 out;
    for (int i = 0; i < 6; ++i) out[i] = v[static_cast<std::size_t>(i)];
    return out;
}

void addPreadjustCommand(CLI::App& app, Context& /*context*/) {
    auto args = std::make_shared<PreadjustArgs>();
    CLI::App* cmd = app.add_subcommand(
        "preadjust",
        "trapezoidal preadjustment from L X0 to L X1 (eqs. 6-10); six-vectors in "
        "their own units (e.g. mm and deg), outputs in those units per second");
    cmd->add_option("--from", args->from, "start P0,R0 (six values)")
        ->required()
        ->check(numberList(kSixVector, kSixNames));
    cmd->add_option("--to", args->to, "end P1,R1 (six values)")
        ->required()
        ->check(numberList(kSixVector, kSixNames));
    cmd->add_option("--duration", args->durationS, "total time t_f (s)")
        ->required()
        ->check(finiteIn(positiveUpTo(kMaxDurationS)));
    cmd->add_option("--lambda1", args->lambda1, "translation lambda1 in (0, 1)")
        ->required()
        ->check(finiteIn(openRange(0.0, 1.0)));
    cmd->add_option("--lambda2", args->lambda2, "rotation lambda2 in (0, 1)")
        ->required()
        ->check(finiteIn(openRange(0.0, 1.0)));
    cmd->add_option("--shape", args->shape,
                    "trapezoid (the paper's, default) or s-curve (jerk-limited, same timing)")
        ->check(CLI::IsMember({"trapezoid", "s-curve"}));
    CLI::Option* dtOption =
        cmd->add_option("--dt", args->dtS, "sample step (s), default t_f/100; at most 1e6 samples")
            ->check(finiteIn(positiveUpTo(kMaxDurationS)));
    cmd->callback([args, dtOption] {
        PreadjustInput input;
        input.from = sixVector(args->from, "--from");
        input.to = sixVector(args->to, "--to");
        input.durationS = args->durationS;
        input.lambdaTranslation = args->lambda1;
        input.lambdaRotation = args->lambda2;
        input.shape = args->shape == "s-curve" ? PreadjustShape::SCurve : PreadjustShape::Trapezoid;
        PreadjustProfile profile;
        switch (profile.plan(input)) {
            case PreadjustStatus::Ok:
                break;
            case PreadjustStatus::InvalidDuration:
                throw UsageError("--duration: must be positive");
            case PreadjustStatus::InvalidLambda:
                throw UsageError(
                    std::string(input.lambdaTranslation > 0.0 && input.lambdaTranslation < 1.0
                                    ? "--lambda2"
                                    : "--lambda1") +
                    ": must lie strictly between 0 and 1");
            case PreadjustStatus::NonFiniteInput:
                throw UsageError("--from/--to: values must be finite");
        }
        const double dt = dtOption->count() > 0 ? args->dtS : input.durationS / 100.0;
        if (!(dt > 0.0)) throw UsageError("--dt: t_f / 100 is too small to step by");
        if (input.durationS / dt > kMaxSamples)
            throw UsageError("--dt: more than a million samples; choose a larger step");

        Json samples = Json::array();
        const auto steps = static_cast<long>(std::ceil(input.durationS / dt - 1e-9));
        for (long k = 0; k <= steps; ++k) {
            const double t = std::min(static_cast<double>(k) * dt, input.durationS);
            samples.push_back({{"t", t}, {"pose", toJson(profile.sample(t))}});
        }
        const TrapezoidPart& p = profile.translation();
        const TrapezoidPart& r = profile.rotation();
        printJson({{"V1", p.minSpeed},
                   {"V2", p.maxSpeed},
                   {"Vm", p.cruiseSpeed},
                   {"t_at", p.accelTimeS},
                   {"a0", toJson(p.acceleration)},
                   {"Omega1", r.minSpeed},
                   {"Omega2", r.maxSpeed},
                   {"Omegam", r.cruiseSpeed},
                   {"t_ar", r.accelTimeS},
                   {"eps0", toJson(r.acceleration)},
                   {"samples", samples}});
    });
}

}  // namespace
M3_COMMAND(addPreadjustCommand)
}  // namespace m3::cli
