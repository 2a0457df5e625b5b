#pragma once
// Compliant towers: each tower top (the cable's exit point) moves in the horizontal plane as
// the first bending mode of its tower, a mass-spring-damper per horizontal axis,
//   m x'' = -k x - c x' + F_h,   k = m (2 pi f)^2,   c = 2 zeta m (2 pi f),
// m the modal mass referred to the top, f the first bending frequency, zeta its damping,
// F_h the horizontal part of the cable's force on the top (catenary plus its transverse modes).
// The vertical force goes into the tower's axial stiffness, far higher: the top does not move
// vertically. Isotropic (a lattice tower of square or triangular plan has equal bending
// stiffness about both axes). Energy: 0.5 m v^2 + 0.5 k x^2. No allocation.
//
// Estimate for the 50 m model's 21 m towers: steel lattice masts of about 2 t (legs and
// bracing of a 21 m mast for a pulley load of 1-3 kN, about 100 kg/m); a cantilever's first
// mode has a modal mass of 0.24 of the shaft referred to the top (uniform Euler-Bernoulli beam,
// 33/140), plus a pulley head of about 100 kg: 0.24 x 2000 + 100 = about 600 kg; lattice masts
// of 20-30 m ring at 2-4 Hz in their first bending mode: 3 Hz, i.e. k = 2.1e5 N/m, a static
// deflection of 5 mm under the cable's ~1 kN. Structural damping of bolted steel lattice:
// 1-2 % of critical (EN 1991-1-4 Annex F, Table F.2: delta_s = 0.05-0.08 for lattice towers,
// zeta = delta / 2 pi = 0.8-1.3 %): 1 %.
#include <array>

#include "core/config/Config.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

class TowerCompliance {
  public:
    TowerCompliance() = default;
    explicit TowerCompliance(const TowerSettings& settings);

    /// False for rigid towers (natural frequency 0): then nothing moves.
    bool enabled() const { return enabled_; }
    /// Accelerations from the horizontal parts of the forces on the tops (N, global).
    void setForces(const std::array<Vec3, kCableCount>& forceN);
    void kick(double hS);
    void drift(double hS);
    /// Static deflection x = F_h / k; velocities zero.
    void settleStatic(const std::array<Vec3, kCableCount>& forceN);
    void setOffsetM(int i, const Vec3& offsetM) {
        offsetM_[i] = Vec3(offsetM.x(), offsetM.y(), 0.0);
    }

    const std::array<Vec3, kCableCount>& offsetsM() const { return offsetM_; }
    const std::array<Vec3, kCableCount>& velocitiesMPerS() const { return velocityMPerS_; }
    double stiffnessNPerM() const { return stiffness_; }
    double modalMassKg() const { return mass_; }
    double energyJ() const;
    /// max_i |k x_i - F_h,i|: the static residual of the last setForces (N).
    double residualN(const std::array<Vec3, kCableCount>& forceN) const;

  private:
    bool enabled_ = false;
    double mass_ = 1.0;
    double stiffness_ = 0.0;
    double damping_ = 0.0;
    std::array<Vec3, kCableCount> offsetM_{};
    std::array<Vec3, kCableCount> velocityMPerS_{};
    std::array<Vec3, kCableCount> accelerationMPerS2_{};
};

}  // namespace m3::sim
