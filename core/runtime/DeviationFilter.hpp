#pragma once
// The low-pass on the cabin's measured deviation from its plan, which sets the compensation's
// bandwidth (Controller::compensatedCabin; the design is argued in DeviationFilter.cpp).
// Second order, critically damped, per axis of the six-vector (translation, small rotation),
// w = 2 pi cornerHz:
//     low pass:        H(s) = w^2 / (s + w)^2
//     ramp following:  H(s) = (w^2 + 2 w s) / (s + w)^2  (the low pass plus 2 / w of its rate)
// cornerHz 0 passes the deviation unfiltered. Allocation-free: it runs in the control loop.
#include "core/config/Config.hpp"
#include "core/geometry/Pose.hpp"

namespace m3 {

class DeviationFilter {
  public:
    explicit DeviationFilter(double cornerHz = 0.0,
                             DeviationFilterKind kind = DeviationFilterKind::LowPass)
        : cornerHz_(cornerHz), kind_(kind) {}

    /// Takes this cycle's measured deviation, dtS after the last; returns the filtered one.
    /// The first finite sample after reset() (or after a non-finite one) seeds the filter at
    /// rest there, so that nothing jumps when the compensation starts.
    const Vec6& update(const Vec6& measured, double dtS);
    void reset() { seeded_ = false; }
    bool seeded() const { return seeded_; }
    const Vec6& value() const { return output_; }
    double cornerHz() const { return cornerHz_; }
    DeviationFilterKind kind() const { return kind_; }

    /// |H(j 2 pi f)| and arg H(j 2 pi f) (rad) of the continuous filter.
    static double gain(double frequencyHz, double cornerHz,
                       DeviationFilterKind kind = DeviationFilterKind::LowPass);
    static double phaseRad(double frequencyHz, double cornerHz,
                           DeviationFilterKind kind = DeviationFilterKind::LowPass);
    /// The damping the compensation adds to a cabin mode at frequencyHz through the platform's
    /// moving mass m (kg): c = m w Im H(j w) (N s/m; negative: it takes damping away).
    static double reactionDampingNsPerM(double movingMassKg, double frequencyHz, double cornerHz,
                                        DeviationFilterKind kind = DeviationFilterKind::LowPass);

  private:
    double cornerHz_ = 0.0;
    DeviationFilterKind kind_ = DeviationFilterKind::LowPass;
    Vec6 output_ = Vec6::Zero();  ///< what the compensation takes
    Vec6 value_ = Vec6::Zero();   ///< the low pass's state
    Vec6 rate_ = Vec6::Zero();
    bool seeded_ = false;
};

}  // namespace m3
