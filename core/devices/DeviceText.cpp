// Names of the device enums and the Result factory (used by every device implementation).
#include <cstdio>

#include "core/devices/CableDrives.hpp"
#include "core/devices/Device.hpp"
#include "core/devices/PoseTracker.hpp"
#include "core/devices/StewartController.hpp"

namespace m3::devices {

const char* toString(LifecycleState state) {
    switch (state) {
        case LifecycleState::Unconfigured:
            return "Unconfigured";
        case LifecycleState::Inactive:
            return "Inactive";
        case LifecycleState::Active:
            return "Active";
        case LifecycleState::Error:
            return "Error";
    }
    return "?";
}

const char* toString(ResultCode code) {
    switch (code) {
        case ResultCode::Ok:
            return "Ok";
        case ResultCode::Refused:
            return "Refused";
        case ResultCode::InvalidArgument:
            return "InvalidArgument";
        case ResultCode::NoResponse:
            return "NoResponse";
        case ResultCode::NoData:
            return "NoData";
        case ResultCode::Fault:
            return "Fault";
    }
    return "?";
}

Result Result::failure(ResultCode code, const char* pattern, ...) {
    Result result;
    result.code = code;
    va_list args;
    va_start(args, pattern);
    char buffer[Reason::capacity() + 1];
    std::vsnprintf(buffer, sizeof buffer, pattern, args);
    va_end(args);
    result.reason.assign(buffer);
    return result;
}

const char* toString(HomingState state) {
    switch (state) {
        case HomingState::NotHomed:
            return "NotHomed";
        case HomingState::Homing:
            return "Homing";
        case HomingState::Homed:
            return "Homed";
    }
    return "?";
}

const char* toString(TrackerLock lock) {
    switch (lock) {
        case TrackerLock::Locked:
            return "Locked";
        case TrackerLock::BeamBroken:
            return "BeamBroken";
        case TrackerLock::Searching:
            return "Searching";
    }
    return "?";
}

}  // namespace m3::devices
