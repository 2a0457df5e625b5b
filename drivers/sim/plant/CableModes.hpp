#pragma once
// Transverse dynamics of the six cables on top of their quasi-static catenaries (CableSet,
// which keeps the static shape and the axial force): per cable the first one or two string
// modes in each of two directions normal to the chord, n in the cable's vertical plane and
// b = normalise(e x z) across it (e the unit chord from the cabin anchor to the tower top).
//
// Derivation (taut string of tension T, mass mu per length, chord length L, x from the cabin
// anchor). Transverse displacement in one direction:
//   y(x, t) = y_a(t) (1 - x/L) + y_t(t) x/L + sum_m q_m(t) sin(m pi x / L),
// the ends y_a (anchor) and y_t (tower top) moving with the cabin and the tower, the chord
// part carried by the quasi-static catenary. The string's potential (T/2) int y'^2 dx splits
// into the chord's (already in the catenary) and (1/2) k_m q_m^2, k_m = T m^2 pi^2 / (2L): the
// cross terms vanish. Its kinetic energy (mu/2) int ydot^2 dx holds (1/2) M_m qdot_m^2,
// M_m = mu L / 2, and the support coupling mu L / (m pi) qdot_m (ydot_a + (-1)^(m+1) ydot_t).
// With the absolute modal coordinate p_m = q_m + c_a y_a + c_t y_t, c_a = 2 / (m pi),
// c_t = (-1)^(m+1) 2 / (m pi), the kinetic energy is (1/2) M_m pdot_m^2 plus a share
// (1/2) M_m c^2 of the ends' motion (0.20 mu L against the string's exact mu L / 3 per end and
// direction: the quasi-static cable's 0.13 mu L, 0.5 kg per cable on the 50 m model, is not
// added to the cabin's 157 kg). Mass decoupled, coupling through stiffness, so the equations
// stay explicit (Verlet-friendly, exactly energy-conserving without damping):
//   M_m pddot_m = -k_m q_m - c_m qdot_m + Q_m,          qdot_m = pdot_m - c_a ydot_a - c_t ydot_t
//   force on the anchor    += e_d [c_a (k_m q_m + c_m qdot_m - Q_m)] + int f (1 - x/L) dx
//   force on the tower top += e_d [c_t (k_m q_m + c_m qdot_m - Q_m)] + int f x/L dx
// where c_a k_m q_m = T m pi q_m / L is the mode's end-slope force, f(x) the aerodynamic load
// per length and Q_m = int f . e_d sin(m pi x / L) dx its modal share. Statically
// (k q = Q) the ends carry int f (1 - x/L) and int f x/L: the whole load, as they must.
// Free vibration with the ends held rings at f_m = (m / 2L) sqrt(T / mu).
// - Drag (cross-flow principle): f = 0.5 rho C_d d |v_n| v_n with v_n the part normal to the
//   chord of (wind at the point - the string's velocity there), at kDragPoints midpoints along
//   the chord; the wind at each point from WindModel (frozen turbulence). Relative velocity
//   makes the aerodynamic damping.
// - Structural damping c_m = 2 zeta sqrt(k_m M_m) on qdot_m (relative to the chord).
// - T is the mean of the catenary's end tensions and L the chord, both low-passed with a time
//   constant of kSlowTimeS (5 s): k_m and M_m follow the path's slow changes adiabatically but
//   are constant over a vibration, which keeps the coupled system exactly conservative without
//   damping (a k_m following the fast tension without the matching second-order end forces,
//   1/2 q^2 dk/dx, would pump energy in: the cabin's 3.5 Hz modulates the tension at twice the
//   string's 1.76 Hz). So the parametric excitation of the strings by the tension's fast
//   fluctuation is not modelled.
// Not modelled: the sag's stiffening of the symmetric in-plane mode (Irvine's lambda^2; the
//   mode is a taut-string mode in both directions), axial waves, the cable's sag in the
//   drag (the points lie on the chord).
// No allocation.
#include <array>

#include "core/catenary/ElasticCatenary.hpp"
#include "core/config/Config.hpp"
#include "drivers/sim/plant/PlantSettings.hpp"

namespace m3::sim {

class WindModel;

class CableModes {
  public:
    static constexpr int kMaxModes = 2;
    static constexpr int kDirections = 2;  ///< 0: in the cable's plane (n), 1: across it (b)
    static constexpr int kDragPoints = 4;

    CableModes() = default;
    CableModes(const CableDynamicsSettings& settings,
               const std::array<CatenaryCable, kCableCount>& cables, double diameterM,
               double gravityMPerS2, double airDensityKgPerM3);

    bool enabled() const { return modes_ > 0; }
    int modes() const { return modes_; }

    /// The ends' places and velocities, the cables' mean tensions; `wind` may be null (still
    /// air). Fills the modal accelerations and the ends' forces (anchorForceN, towerForceN).
    void evaluate(const std::array<Vec3, kCableCount>& anchorM,
                  const std::array<Vec3, kCableCount>& anchorVelocityMPerS,
                  const std::array<Vec3, kCableCount>& towerM,
                  const std::array<Vec3, kCableCount>& towerVelocityMPerS,
                  const std::array<double, kCableCount>& tensionN, const WindModel* wind);
    /// Static deflection under the load at rest (ends still): q = Q / k, pdot = 0; the ends'
    /// forces are then the load's shares.
    void settleStatic(const std::array<Vec3, kCableCount>& anchorM,
                      const std::array<Vec3, kCableCount>& towerM,
                      const std::array<double, kCableCount>& tensionN, const WindModel* wind);
    static constexpr double kSlowTimeS = 5.0;
    /// Once per plant step: the slow tension and chord the modal stiffness and mass use.
    void track(const std::array<double, kCableCount>& tensionN,
               const std::array<Vec3, kCableCount>& anchorM,
               const std::array<Vec3, kCableCount>& towerM, double dtS);
    /// Once per plant step, after the wind has stepped: the wind at the drag points (the gusts
    /// change once per step; the points move by far less than a gust's length in a step).
    /// Until the first call, and in settleStatic, the wind is looked up at each evaluation.
    void sampleWind(const WindModel& wind, const std::array<Vec3, kCableCount>& anchorM,
                    const std::array<Vec3, kCableCount>& towerM);
    /// pdot += h pddot (Verlet kick).
    void kick(double hS);
    /// q += h qdot with the ends' velocities (Verlet drift), in the directions of the last
    /// evaluation.
    void drift(double hS, const std::array<Vec3, kCableCount>& anchorVelocityMPerS,
               const std::array<Vec3, kCableCount>& towerVelocityMPerS);

    const Vec3& anchorForceN(int i) const { return anchorForceN_[i]; }
    const Vec3& towerForceN(int i) const { return towerForceN_[i]; }
    /// Kinetic (0.5 M pdot^2) plus strain (0.5 k q^2) energy of all modes (J).
    double energyJ() const;
    double amplitudeM(int cable, int mode, int direction) const {
        return q_[cable][mode][direction];
    }
    void setAmplitudeM(int cable, int mode, int direction, double qM) {
        q_[cable][mode][direction] = qM;
    }
    const Vec3& direction(int cable, int d) const { return directions_[cable][d]; }
    /// f_m = (m / 2L) sqrt(T / mu) at the last evaluation (Hz).
    double frequencyHz(int cable, int mode) const;
    double massPerLengthKgPerM(int cable) const { return massPerLength_[cable]; }

  private:
    void computeLoads(int i, const Vec3& anchorM, const Vec3& anchorVelocity, const Vec3& towerM,
                      const Vec3& towerVelocity, double tensionN, const WindModel* wind,
                      bool still);

    int modes_ = 0;
    double dampingRatio_ = 0.0;
    double dragPerLength_ = 0.0;  ///< 0.5 rho C_d d (kg/m^2)
    std::array<double, kCableCount> massPerLength_{};

    using ModeArray = std::array<std::array<double, kDirections>, kMaxModes>;
    std::array<ModeArray, kCableCount> q_{};
    std::array<ModeArray, kCableCount> pDot_{};
    std::array<ModeArray, kCableCount> pDDot_{};
    std::array<ModeArray, kCableCount> load_{};  ///< Q_m per direction
    std::array<std::array<double, kMaxModes>, kCableCount> stiffness_{};
    std::array<std::array<double, kMaxModes>, kCableCount> modalMass_{};
    std::array<std::array<double, kMaxModes>, kCableCount> damping_{};
    std::array<std::array<Vec3, kDirections>, kCableCount> directions_{};
    /// sin(m pi x / L) at the drag points.
    std::array<std::array<double, kDragPoints>, kMaxModes> shape_{};
    std::array<std::array<Vec3, kDragPoints>, kCableCount> windAtMPerS_{};
    bool windSampled_ = false;
    std::array<double, kCableCount> slowTensionN_{};
    std::array<double, kCableCount> slowLengthM_{};
    std::array<Vec3, kCableCount> anchorForceN_{};
    std::array<Vec3, kCableCount> towerForceN_{};
};

}  // namespace m3::sim
