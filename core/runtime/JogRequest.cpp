#include "core/runtime/JogRequest.hpp"

#include <cmath>

namespace m3 {

const char* toString(JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return "cable";
        case JogKind::Leg:
            return "leg";
        case JogKind::CabinCartesian:
            return "cabin";
        case JogKind::PlatformCartesian:
            return "platform";
    }
    return "unknown";
}

const char* toString(JogMode mode) {
    switch (mode) {
        case JogMode::Continuous:
            return "continuous";
        case JogMode::Incremental:
            return "incremental";
    }
    return "unknown";
}

int jogAxisCount(JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return kCableCount;
        case JogKind::Leg:
            return kLegCount;
        case JogKind::CabinCartesian:
        case JogKind::PlatformCartesian:
            return 3;
    }
    return 0;
}

void describeJogAxis(JogKind kind, int axis, SafetyText& out) {
    static const char* const kAxes[] = {"x", "y", "z"};
    if (kind == JogKind::CabinCartesian || kind == JogKind::PlatformCartesian)
        out.format("%s %s", toString(kind), axis >= 0 && axis < 3 ? kAxes[axis] : "?");
    else
        out.format("%s %d", toString(kind), axis + 1);
}

const std::vector<double>& jogSteps(const JogConfig& config, JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return config.cableStepsM;
        case JogKind::Leg:
            return config.legStepsM;
        case JogKind::CabinCartesian:
            return config.cabinStepsM;
        case JogKind::PlatformCartesian:
            break;
    }
    return config.platformStepsM;
}

double jogMaxSpeed(const JogConfig& config, JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return config.cableMaxSpeedMPerS;
        case JogKind::Leg:
            return config.legMaxSpeedMPerS;
        case JogKind::CabinCartesian:
            return config.cabinMaxSpeedMPerS;
        case JogKind::PlatformCartesian:
            break;
    }
    return config.platformMaxSpeedMPerS;
}

double jogAccel(const JogConfig& config, JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return config.cableAccelMPerS2;
        case JogKind::Leg:
            return config.legAccelMPerS2;
        case JogKind::CabinCartesian:
            return config.cabinAccelMPerS2;
        case JogKind::PlatformCartesian:
            break;
    }
    return config.platformAccelMPerS2;
}

bool validateJogRequest(const JogRequest& r, const JogConfig& config, SafetyText& reason) {
    const int kindIndex = static_cast<int>(r.kind);
    if (kindIndex < 0 || kindIndex > static_cast<int>(JogKind::PlatformCartesian)) {
        reason.format("jog refused: unknown kind %d", kindIndex);
        return false;
    }
    if (r.mode != JogMode::Continuous && r.mode != JogMode::Incremental) {
        reason.format("jog refused: unknown mode %d", static_cast<int>(r.mode));
        return false;
    }
    const int axes = jogAxisCount(r.kind);
    if (r.axis < 0 || r.axis >= axes) {
        reason.format("jog refused: %s axis %d out of range (0 .. %d)", toString(r.kind), r.axis,
                      axes - 1);
        return false;
    }
    SafetyText axis;
    describeJogAxis(r.kind, r.axis, axis);
    if (!std::isfinite(r.speedFraction) || !(r.speedFraction > 0.0) || r.speedFraction > 1.0) {
        reason.format("jog refused: %s speed fraction %g outside (0, 1] of %.4f m/s", axis.c_str(),
                      r.speedFraction, jogMaxSpeed(config, r.kind));
        return false;
    }
    if (r.mode == JogMode::Continuous) {
        if (r.direction != 1 && r.direction != -1) {
            reason.format("jog refused: %s direction %d (+1 or -1)", axis.c_str(), r.direction);
            return false;
        }
        return true;
    }
    const std::vector<double>& steps = jogSteps(config, r.kind);
    const double largest = steps.empty() ? 0.0 : steps.back();
    if (!std::isfinite(r.stepM) || r.stepM == 0.0 || std::abs(r.stepM) > largest * (1.0 + 1e-12)) {
        reason.format("jog refused: %s step %g mm outside 0 < |step| <= %g mm (jog.%s_steps_mm)",
                      axis.c_str(), 1e3 * r.stepM, 1e3 * largest, toString(r.kind));
        return false;
    }
    return true;
}

}  // namespace m3
