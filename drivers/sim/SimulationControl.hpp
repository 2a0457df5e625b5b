#pragma once
// Run-time control of the simulated world that the real machine does not have: inject and
// clear faults, list them. For operators and test scripts, never for the controller.
#include <cstddef>
#include <span>

#include "drivers/sim/FaultBook.hpp"

namespace m3::sim {

class SimulationControl {
  public:
    virtual ~SimulationControl() = default;

    /// Schedules `spec` (its start_s is simulated time; a start in the past acts now).
    virtual devices::Result injectFault(const FaultSpec& spec, FaultId& id) = 0;
    virtual devices::Result clearFault(FaultId id) = 0;
    virtual void clearAllFaults() = 0;
    /// Faults acting now (and, with includeScheduled, those still to come), at most
    /// out.size() of them; returns how many were written.
    virtual std::size_t listFaults(std::span<FaultRecord> out, bool includeScheduled) const = 0;
    /// Simulated time (s).
    virtual double timeS() const = 0;
};

}  // namespace m3::sim
