#pragma once
// Shared by the machine service's real-time tests: the newest snapshot, and waiting (wall
// clock) for one that satisfies a condition.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/service/MachineService.hpp"

namespace m3::test {

inline double wallSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline app::ServiceSnapshot latest(app::MachineService& service) {
    app::ServiceSnapshot s;
    EXPECT_TRUE(service.latest(s));
    return s;
}

/// Polls the snapshot until pred holds (true) or timeoutS of wall time pass (false); `last`
/// gets the snapshot seen last either way.
template <typename Pred>
bool waitFor(app::MachineService& service, double timeoutS, Pred pred,
             app::ServiceSnapshot* last = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    app::ServiceSnapshot s;
    while (wallSince(t0) < timeoutS) {
        if (service.latest(s) && pred(s)) {
            if (last) *last = s;
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (last) *last = s;
    return false;
}

}  // namespace m3::test
