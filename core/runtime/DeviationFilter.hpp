#pragma once
// The low-pass on the cabin's measured deviation from its plan, which sets the compensation's
// bandwidth (Controller::compensatedCabin; the design is argued in DeviationFilter.cpp).
// Second order, critically damped, per axis of the six-vector (translation, small rotation):
//     H(s) = w^2 / (s + w)^2,  w = 2 pi cornerHz.
// cornerHz 0 passes the deviation unfiltered. Allocation-free: it runs in the control loop.
#include "core/geometry/Pose.hpp"

namespace m3 {

class DeviationFilter {
  public:
    explicit DeviationFilter(double cornerHz = 0.0) : cornerHz_(cornerHz) {}

    /// Takes this cycle's measured deviation, dtS after the last; returns the filtered one.
    /// The first finite sample after reset() (or after a non-finite one) seeds the filter at
    /// rest there, so that nothing jumps when the compensation starts.
    const Vec6& update(const Vec6& measured, double dtS);
    void reset() { seeded_ = false; }
    bool seeded() const { return seeded_; }
    const Vec6& value() const { return value_; }
    double cornerHz() const { return cornerHz_; }

    /// |H(j 2 pi f)| and arg H(j 2 pi f) (rad) of the continuous filter.
    static double gain(double frequencyHz, double cornerHz);
    static double phaseRad(double frequencyHz, double cornerHz);
    /// The damping the compensation adds to a cabin mode at frequencyHz through the platform's
    /// moving mass m (kg): c = m w Im H(j w) (N s/m; negative: it takes damping away).
    static double reactionDampingNsPerM(double movingMassKg, double frequencyHz, double cornerHz);

  private:
    double cornerHz_ = 0.0;
    Vec6 value_ = Vec6::Zero();
    Vec6 rate_ = Vec6::Zero();
    bool seeded_ = false;
};

}  // namespace m3
