#pragma once
// The lifecycle rules of Device in one place, so that every implementation (simulator or
// hardware) refuses the same transitions with the same reasons.
#include <cstdint>

#include "core/devices/Device.hpp"

namespace m3::devices {

enum class Transition : std::uint8_t { Configure, Activate, Deactivate, Reset };
const char* toString(Transition transition);

class Lifecycle {
  public:
    LifecycleState state() const { return state_; }
    bool is(LifecycleState state) const { return state_ == state; }
    /// Reason of the last entry into Error.
    const Reason& errorReason() const { return errorReason_; }

    /// Whether `transition` is allowed now; if not, a Refused result naming the state.
    /// `device` names the device in the reason ("pulse card").
    Result check(Transition transition, const char* device) const;
    /// check(), then whether the device answers at all ("<transition>: <device> not
    /// answering"): what a device asks before configure, activate and deactivate.
    Result admit(Transition transition, const char* device, bool answering) const;

    /// Takes the transition (call after check() and after the device did its part).
    void complete(Transition transition);

    /// Latches Error with its reason; the state before it decides where reset() returns.
    [[gnu::format(printf, 2, 3)]] void fail(const char* pattern, ...);

  private:
    LifecycleState state_ = LifecycleState::Unconfigured;
    bool configured_ = false;  ///< configure() completed before the error
    Reason errorReason_;
};

}  // namespace m3::devices
