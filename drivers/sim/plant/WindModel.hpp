#pragma once
// Wind at the cabin: a mean horizontal wind plus turbulent gusts, and the drag it puts on the
// cabin. Each gust component (along-wind u, cross-wind v, vertical w) is first-order filtered
// white noise (an Ornstein-Uhlenbeck process), stepped exactly:
//   g[k+1] = a g[k] + sigma sqrt(1 - a^2) n[k],  a = exp(-dt / T),  n ~ N(0, 1),
// so its stationary standard deviation is sigma and its autocorrelation exp(-|tau| / T) for
// any step. The spectrum 4 sigma^2 T / (1 + (2 pi f T)^2) has the low-frequency level and the
// integral time scale T = L / U of a Kaimal spectrum of integral length L (the Kaimal spectrum
// falls as f^(-5/3) at high frequency, this one as f^(-2): a little less energy in fast gusts).
// sigma_u = I U, sigma_v = 0.8 sigma_u, sigma_w = 0.5 sigma_u; L_v = L_u / 3, L_w = 0.08 L_u
// (IEC 61400-1 Kaimal model ratios). The time scales use max(U, 0.5 m/s).
//
// Drag: F = 0.5 rho C_d A |v_rel| v_rel with v_rel = wind - velocity of the centre of pressure.
#include <cstdint>

#include "core/geometry/Pose.hpp"
#include "drivers/sim/plant/GaussianSource.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

class WindModel {
  public:
    /// `dragAreaM2` is used when settings.dragAreaM2 is 0. Gusts start from a draw of their
    /// stationary distribution, so statistics hold from t = 0.
    WindModel(const WindSettings& settings, double dragAreaM2, std::uint64_t seed);

    /// Changes the mean wind and turbulence at run time (gusts rescale to the new sigma).
    void setSettings(const WindSettings& settings);
    void step(double dtS);

    /// Wind velocity now, global frame (m/s).
    Vec3 velocityMPerS() const;
    Vec3 meanVelocityMPerS() const;
    /// Drag on a body moving at `bodyVelocityMPerS` (global).
    Vec3 dragForceN(const Vec3& bodyVelocityMPerS) const;
    /// 0.5 rho C_d A.
    double dragFactorKgPerM() const { return dragFactor_; }
    const WindSettings& settings() const { return settings_; }
    /// Along-wind gust time scale T_u (s).
    double timeScaleS() const { return timeScaleS_[0]; }

  private:
    void derive();

    WindSettings settings_;
    double defaultAreaM2_ = 0.0;
    GaussianSource normal_;
    Vec3 along_ = Vec3::UnitX();
    Vec3 across_ = Vec3::UnitY();
    double sigma_[3] = {0.0, 0.0, 0.0};
    double timeScaleS_[3] = {1.0, 1.0, 1.0};
    double gustUnit_[3] = {0.0, 0.0, 0.0};  ///< gusts in units of their sigma
    double dragFactor_ = 0.0;
    double cachedDtS_ = -1.0;
    double decay_[3] = {0.0, 0.0, 0.0};
    double drive_[3] = {0.0, 0.0, 0.0};
};

}  // namespace m3::sim
