#include "drivers/sim/FaultBook.hpp"

#include <algorithm>

namespace m3::sim {

using devices::Result;
using devices::ResultCode;

Result FaultBook::add(const FaultSpec& spec, double nowS, FaultId& id) {
    Result valid = validate(spec);
    if (!valid.ok()) return valid;
    if (count_ == kCapacity) {
        // Make room by forgetting faults that are over.
        std::size_t kept = 0;
        for (std::size_t i = 0; i < count_; ++i) {
            const FaultSpec& s = records_[i].spec;
            if (s.startS + s.durationS > nowS) records_[kept++] = records_[i];
        }
        count_ = kept;
    }
    if (count_ == kCapacity) {
        return Result::failure(ResultCode::Refused, "fault table full (%zu faults active or due)",
                               kCapacity);
    }
    id = nextId_++;
    records_[count_++] = {id, spec};
    return Result::success();
}

bool FaultBook::remove(FaultId id) {
    for (std::size_t i = 0; i < count_; ++i) {
        if (records_[i].id != id) continue;
        std::copy(records_.begin() + static_cast<std::ptrdiff_t>(i + 1),
                  records_.begin() + static_cast<std::ptrdiff_t>(count_),
                  records_.begin() + static_cast<std::ptrdiff_t>(i));
        --count_;
        return true;
    }
    return false;
}

void FaultBook::clear() {
    count_ = 0;
}

EffectiveFaults FaultBook::effective(FaultDevice device, int channel, double timeS) const {
    EffectiveFaults e;
    double keep = 1.0;  // chance that a call survives every intermittent fault
    for (std::size_t i = 0; i < count_; ++i) {
        const FaultSpec& s = records_[i].spec;
        if (s.device != device || !s.activeAt(timeS)) continue;
        if (s.channel != kAllChannels && s.channel != channel) continue;
        switch (s.mode) {
            case FaultMode::Off:
                e.off = true;
                break;
            case FaultMode::Stuck:
                e.stuck = true;
                break;
            case FaultMode::Garbage:
                e.garbage = true;
                e.garbageKind = s.garbage;
                break;
            case FaultMode::Wrong:
                e.wrong = true;
                e.offset += s.bias + s.driftPerS * (timeS - s.startS);
                break;
            case FaultMode::Delayed:
                e.delayS = std::max(e.delayS, s.delayS);
                break;
            case FaultMode::Intermittent:
                keep *= 1.0 - s.dropFraction;
                break;
            case FaultMode::WinchFault:
                e.winchFault = true;
                break;
            case FaultMode::LegOverload:
                e.legOverload = true;
                e.extraForceN = std::max(e.extraForceN, s.forceN);
                break;
            case FaultMode::BeamBreak:
                e.beamBreak = true;
                break;
        }
    }
    e.dropFraction = 1.0 - keep;
    return e;
}

}  // namespace m3::sim
