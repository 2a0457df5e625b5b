#include "core/devices/Lifecycle.hpp"

namespace m3::devices {

const char* toString(Transition transition) {
    switch (transition) {
        case Transition::Configure:
            return "configure";
        case Transition::Activate:
            return "activate";
        case Transition::Deactivate:
            return "deactivate";
        case Transition::Reset:
            return "reset";
    }
    return "?";
}

Result Lifecycle::admit(Transition transition, const char* device, bool answering) const {
    if (Result r = check(transition, device); !r.ok()) return r;
    if (!answering)
        return Result::failure(ResultCode::NoResponse, "%s: %s not answering", toString(transition),
                               device);
    return Result::success();
}

Result Lifecycle::check(Transition transition, const char* device) const {
    const char* what = toString(transition);
    const char* now = toString(state_);
    switch (transition) {
        case Transition::Configure:
            if (state_ == LifecycleState::Unconfigured) return Result::success();
            if (state_ == LifecycleState::Error) {
                return Result::failure(ResultCode::Refused, "%s: %s is in Error; reset first", what,
                                       device);
            }
            return Result::failure(ResultCode::Refused, "%s: %s already configured (state %s)",
                                   what, device, now);
        case Transition::Activate:
            if (state_ == LifecycleState::Inactive) return Result::success();
            if (state_ == LifecycleState::Unconfigured) {
                return Result::failure(ResultCode::Refused,
                                       "%s: %s not configured; configure first", what, device);
            }
            if (state_ == LifecycleState::Error) {
                return Result::failure(ResultCode::Refused, "%s: %s is in Error; reset first", what,
                                       device);
            }
            return Result::failure(ResultCode::Refused, "%s: %s already active", what, device);
        case Transition::Deactivate:
            if (state_ == LifecycleState::Active) return Result::success();
            return Result::failure(ResultCode::Refused, "%s: %s is not active (state %s)", what,
                                   device, now);
        case Transition::Reset:
            if (state_ == LifecycleState::Error) return Result::success();
            return Result::failure(ResultCode::Refused, "%s: %s has no error to reset (state %s)",
                                   what, device, now);
    }
    return Result::failure(ResultCode::Refused, "unknown transition");
}

void Lifecycle::complete(Transition transition) {
    switch (transition) {
        case Transition::Configure:
            configured_ = true;
            state_ = LifecycleState::Inactive;
            break;
        case Transition::Activate:
            state_ = LifecycleState::Active;
            break;
        case Transition::Deactivate:
            state_ = LifecycleState::Inactive;
            break;
        case Transition::Reset:
            state_ = configured_ ? LifecycleState::Inactive : LifecycleState::Unconfigured;
            break;
    }
}

void Lifecycle::fail(const char* pattern, ...) {
    va_list args;
    va_start(args, pattern);
    char buffer[Reason::capacity() + 1];
    std::vsnprintf(buffer, sizeof buffer, pattern, args);
    va_end(args);
    errorReason_.assign(buffer);
    state_ = LifecycleState::Error;
}

}  // namespace m3::devices
