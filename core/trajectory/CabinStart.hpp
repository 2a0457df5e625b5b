#pragma once
// Where the controller puts the cabin for a feed target (a path's start, a station to keep):
// the cabin carrying the feed with the configured tilt split, theta by the planner, and the
// unstretched cable lengths of that equilibrium on the nominal model. The simulated world
// powers up there, and the winch encoders' zero is calibrated to those lengths.
#include <array>

#include "core/config/Config.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/workspace/ReferencePaths.hpp"

namespace m3 {

struct CabinStart {
    ThetaPlanStatus status = ThetaPlanStatus::InvalidInput;
    const char* reason = "";                     ///< static text when not Ok
    Vec6 cabinPose = Vec6::Zero();               ///< x, y, z, psi, phi, theta
    std::array<double, kCableCount> lengthsM{};  ///< unstretched L0 for it
    bool ok() const { return status == ThetaPlanStatus::Ok; }
};

CabinStart planCabinStart(const Config& config, const FeedTarget& feed);

}  // namespace m3
