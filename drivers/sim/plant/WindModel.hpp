#pragma once
// Wind over the machine: a mean horizontal wind plus turbulent gusts, the wind at any place
// (frozen turbulence) and the drag it puts on the cabin.
//
// Gusts. Each component (along-wind u, cross-wind v, vertical w) is, in units of its sigma,
// either (gust_spectrum 0) one first-order filtered white noise (Ornstein-Uhlenbeck), stepped
// exactly:
//   g[k+1] = a g[k] + sqrt(1 - a^2) n[k],  a = exp(-dt / T),  n ~ N(0, 1),
// with spectrum 4 sigma^2 T / (1 + (2 pi f T)^2) (falls as f^-2), or (gust_spectrum 1) the
// Kaimal spectrum of IEC 61400-1 (falls as f^(-5/3)) realised as a sum of 14 such processes
// (GustSpectrum.hpp). Both have stationary standard deviation sigma and integral time scale
// T = L / U for any step. sigma_u = I U, sigma_v = 0.8 sigma_u, sigma_w = 0.5 sigma_u;
// L_v = L_u / 3, L_w = 0.08 L_u (IEC 61400-1 Kaimal model ratios). The time scales use
// max(U, 0.5 m/s).
//
// Frozen turbulence (Taylor's hypothesis). The gusts above are those at a reference plane
// across the wind, `reachM` upwind of the global origin; the gust at a point x is the one
// that passed the reference plane (along . x + reachM) / U earlier (U >= 0.5 m/s), with full
// coherence across the wind (the cables' and cabin's separations across the wind are a small
// fraction of L_v). The past gusts sit in a ring buffer allocated at construction (one sample
// per step, capacity for 2 reachM at 0.5 m/s, at most 2^18 samples; longer delays are clamped
// to the oldest sample) and filled at construction with the process's own past, so the
// statistics hold everywhere from t = 0. A run-time change of the mean speed keeps the buffer:
// the delays change with U at once.
//
// Drag: F = 0.5 rho C_d A |v_rel| v_rel with v_rel = wind - velocity of the centre of pressure.
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry/Pose.hpp"
#include "drivers/sim/plant/GaussianSource.hpp"
#include "drivers/sim/plant/GustSpectrum.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

class WindModel {
  public:
    /// `dragAreaM2` is used when settings.dragAreaM2 is 0. Gusts start from a draw of their
    /// stationary distribution, so statistics hold from t = 0. With `reachM` > 0 the model
    /// keeps a history of `stepS` samples for the wind at places (see above); without, every
    /// place sees the reference gust.
    WindModel(const WindSettings& settings, double dragAreaM2, std::uint64_t seed,
              double reachM = 0.0, double stepS = 1e-3);

    /// Changes the mean wind and turbulence at run time (gusts rescale to the new sigma).
    void setSettings(const WindSettings& settings);
    void step(double dtS);

    /// Wind velocity now at the reference plane, global frame (m/s).
    Vec3 velocityMPerS() const;
    /// Wind velocity now at `pointM` (global), frozen turbulence. No allocation.
    Vec3 velocityAtMPerS(const Vec3& pointM) const;
    Vec3 meanVelocityMPerS() const;
    /// Drag on a body moving at `bodyVelocityMPerS` (global), in the reference gust.
    Vec3 dragForceN(const Vec3& bodyVelocityMPerS) const;
    /// Drag on a body at `pointM` moving at `bodyVelocityMPerS`.
    Vec3 dragForceAtN(const Vec3& pointM, const Vec3& bodyVelocityMPerS) const;
    /// 0.5 rho C_d A.
    double dragFactorKgPerM() const { return dragFactor_; }
    const WindSettings& settings() const { return settings_; }
    /// Along-wind gust time scale T_u (s).
    double timeScaleS() const { return timeScaleS_[0]; }
    /// Delay of the gust at `pointM` behind the reference plane (s), as used.
    double delayS(const Vec3& pointM) const;
    double reachM() const { return reachM_; }

  private:
    void derive();
    void stepProcesses(double dtS);
    Vec3 gustUnitsNow() const;
    Vec3 velocityFromUnits(const Vec3& units) const;

    static constexpr int kTerms = GustSpectrumFit::kTerms;
    WindSettings settings_;
    double defaultAreaM2_ = 0.0;
    GaussianSource normal_;
    Vec3 along_ = Vec3::UnitX();
    Vec3 across_ = Vec3::UnitY();
    double sigma_[3] = {0.0, 0.0, 0.0};
    double timeScaleS_[3] = {1.0, 1.0, 1.0};
    /// Per component the processes (one for the first-order spectrum), unit variance.
    std::array<std::array<double, kTerms>, 3> state_{};
    std::array<std::array<double, kTerms>, 3> decay_{};
    std::array<std::array<double, kTerms>, 3> drive_{};
    std::array<double, kTerms> weight_{};  ///< sqrt of each term's variance fraction
    int terms_ = 1;
    double dragFactor_ = 0.0;
    double cachedDtS_ = -1.0;

    // Frozen turbulence history (gusts in sigma units), newest at head_.
    double reachM_ = 0.0;
    double historyStepS_ = 1e-3;
    std::vector<Vec3> history_;
    std::size_t head_ = 0;
    std::size_t filled_ = 0;
};

}  // namespace m3::sim
