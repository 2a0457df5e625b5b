#pragma once
// The physics plant: the "real world" the simulated pulse card, motion controller and laser
// tracker act on (DESIGN §3.10, §4). It implements PlantPort, the only door the simulators use.
//
// Model
// - The cabin with the Stewart platform's fixed part is one rigid body in 6 DOF (mass, CoG and
//   an estimated inertia: CabinMassModel), hanging on six cables (CableSet): quasi-static,
//   massless elastic catenaries recomputed at every substep from the true anchor and tower-top
//   positions and the true unstretched lengths, with a dashpot along each chord. On top of
//   them (plant.cables.modes > 0) each cable's first one or two transverse string modes in and
//   out of its plane (CableModes: support excitation from both ends, drag of the wind normal
//   to the cable, the modes' end forces fed back into the cabin and the tower tops).
// - Towers (plant.towers.natural_frequency_hz > 0): each tower top is the first bending mode
//   of its tower in the horizontal plane (TowerCompliance), driven by the cable's force on it;
//   the cable's exit point moves with it.
// - Unstretched length of cable i: L0_i = (length the controller believes at encoder zero,
//   given to settle()) + the plant's zero offset + true winding radius x motor angle / gear
//   ratio, all times (1 + the cable's bedding-in strain).
// - The Stewart platform is the plant's own (PlantParameters::stewartGeometry, baseInCabin):
//   forward kinematics, load and the feed's truth use it; the tracker sees targetPose().
// - Winches: WinchServo (position loop, speed and torque limits, brake). Legs: LegActuator
//   (second-order servo with the catalogue limits, stroke ends, overload trip). The platform's
//   pose, twist and reaction wrench on the cabin: PlatformLoad (core forward kinematics and
//   inverse dynamics); the moving body rides in the cabin's composite inertia.
// - Wind: WindModel (mean + first-order or Kaimal gusts, frozen turbulence: the cabin and each
//   point of the cables see the gust at their own places), drag at the centre of pressure on
//   the cabin axis and along the cables. Structural damping: chord dashpots, a small angular
//   dashpot.
//
// Integration
// - Fixed plant step `stepS` (default 1 ms): winches, legs, platform and wind advance once per
//   step; the cabin on its cables advances in `substeps` (default 1) Störmer-Verlet
//   (kick-drift-kick leapfrog) substeps of h = stepS / substeps (the cable modes and the tower
//   tops kicked and drifted with the cabin, forces from positions), with the cable lengths
//   interpolated linearly across the step. Verlet is symplectic and second order: with
//   damping off its energy error stays bounded (no drift) at (omega h)^2 / 4 of a mode's
//   energy, and its frequency error is (omega h)^2 / 24. One catenary evaluation per cable and
//   substep (the end-of-substep force is reused). Velocity-dependent forces (dashpots, drag)
//   use the half-step velocity.
// - Why h = 1 ms: the stiffest mode of the 50 m model (axial cable stiffness through the
//   catenary tangent stiffness, from PlantModes) is 12.7 Hz at the zenith and 21 Hz at the 40
//   deg zenith limit, omega = 133 rad/s. Verlet is stable for omega h < 2: h = 1 ms gives
//   omega h = 0.13 (a margin of 15), frequency error 0.07 %, energy wobble 0.4 % of a mode's
//   energy (0.15 % measured at the zenith). The full-scale configuration's modes are below
//   2 Hz. The cables' string modes (1.7 Hz, 3.4 Hz for the second, on the 50 m model) and the
//   towers (3 Hz) are slower than the stiffest cabin mode. Their cost (tests/bench/plant_bench.cpp,
//   legs moving, 2 substeps): 3.9 ms of CPU per simulated second without them, 7.4 ms with
//   them (the Kaimal gusts' 42 processes, the drag at 4 points of each cable, the modes), i.e.
//   the 1260 s arc's plant in about 9.4 s instead of 4.9 s. More substeps buy nothing here and cost
//   0.9 ms per simulated second each (see tests/bench/plant_bench.cpp); raise them for a stiffer
//   machine. The plant step of 1 ms also keeps the leg servo (30 Hz) at omega dt = 0.19, where its
//   saturated phases are integrated by Euler, and gives the simulators a 1 ms time grid.
// - The clock is virtual: advanceTo()/step() run as fast as the machine allows (time is
//   steps x stepS, exactly). RealTimePacer paces a loop to the wall clock when wanted.
//
// Not thread-safe: one owner drives it (the simulators' scheduler). No allocation in step().
#include <array>
#include <cstdint>

#include "core/statics/CabinStatics.hpp"
#include "core/stewart/StewartGeometry.hpp"
#include "drivers/sim/PlantPort.hpp"
#include "drivers/sim/plant/CabinMassModel.hpp"
#include "drivers/sim/plant/CableModes.hpp"
#include "drivers/sim/plant/CableSet.hpp"
#include "drivers/sim/plant/LegActuator.hpp"
#include "drivers/sim/plant/PlantParameters.hpp"
#include "drivers/sim/plant/PlatformLoad.hpp"
#include "drivers/sim/plant/TowerCompliance.hpp"
#include "drivers/sim/plant/WinchServo.hpp"
#include "drivers/sim/plant/WindModel.hpp"

namespace m3::sim {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct PlantSettleResult {
    bool ok = false;
    const char* reason = "";                                 ///< static text when !ok
    StaticsStatus macroStatus = StaticsStatus::InvalidPose;  ///< MacroForwardKinematics
    int macroIterations = 0;
    int refineIterations = 0;  ///< Newton steps on the plant's own (per-cable) model
    Vec6 cabinPose = Vec6::Zero();
    /// |static force| and |static moment| left on the cabin at rest there (N, N m).
    double forceResidualN = 0.0;
    double momentResidualNm = 0.0;
    /// max |k x - F_h| over the tower tops at rest (N); 0 with rigid towers.
    double towerResidualN = 0.0;
    int towerPasses = 0;  ///< fixed-point passes over the towers' static deflection
};

struct PlantEnergy {
    double kineticJ = 0.0;
    double gravityJ = 0.0;     ///< suspended masses, from z = 0
    double cableJ = 0.0;       ///< strain + own weight of the six catenaries
    double cableModesJ = 0.0;  ///< the cables' transverse modes (CableModes::energyJ)
    double towersJ = 0.0;      ///< the tower tops (TowerCompliance::energyJ)
    double totalJ() const { return kineticJ + gravityJ + cableJ + cableModesJ + towersJ; }
};

/// Everything worth logging, at one instant.
struct PlantSnapshot {
    double timeS = 0.0;
    Vec6 cabinPose = Vec6::Zero();           ///< x, y, z, psi, phi, theta (m, rad)
    Vec3 cabinVelocityMPerS = Vec3::Zero();  ///< of the cabin frame origin, global
    Vec3 cabinAngularVelocityRadPerS = Vec3::Zero();
    std::array<double, kCableCount> tensionCabinN{};
    std::array<double, kCableCount> tensionTowerN{};
    std::array<double, kCableCount> unstretchedLengthM{};
    std::array<double, kCableCount> winchMotorAngleRad{};
    std::array<bool, kCableCount> cableSlack{};
    std::array<bool, kCableCount> cableFailed{};
    std::array<bool, kCableCount> winchFaulted{};
    Vec6 legLengthM = Vec6::Zero();  ///< true, joint to joint
    Vec6 legForceN = Vec6::Zero();
    std::array<bool, kLegCount> legTripped{};
    std::array<bool, kLegCount> legStuck{};
    Vec6 platformPose = Vec6::Zero();  ///< in the base frame
    /// The feed platform's true pose, global: cabin x the plant's own base registration x
    /// platform (forward kinematics on the plant's own joints).
    Transform feedGlobal = Transform::Identity();
    Vec3 windVelocityMPerS = Vec3::Zero();
    Vec3 windForceN = Vec3::Zero();
};

class Plant final : public PlantPort {
  public:
    /// Builds the machine; it does nothing until settle() has placed the cabin.
    /// Throws std::invalid_argument for parameters it cannot simulate.
    explicit Plant(const PlantParameters& parameters);

    // --- PlantPort (indices out of 0..5 are ignored; getters then return NaN) ---
    double timeS() const override;
    /// The reference advances at its rate for settings.timing.referenceExtrapolationS after
    /// the call (a pulse train at that frequency), then holds.
    void setWinchReference(int i, double motorAngleRad, double motorSpeedRadPerS) override;
    double winchMotorAngleRad(int i) const override;
    /// Tension at the tower end x true drum radius / gear ratio.
    double winchMotorTorqueNm(int i) const override;
    void setWinchEnabled(int i, bool enabled) override;
    /// In the leg encoder's terms (the true length is this plus the leg's zero offset).
    void setLegReference(int i, double lengthM, double velocityMPerS) override;
    double legLengthM(int i) const override;
    double legForceN(int i) const override;
    void setLegsEnabled(bool enabled) override;
    double legEncoderLengthM(int i) const override;
    Transform cabinPose() const override;
    /// The cabin with the plant's own target registration (PlantParameters::targetInCabin).
    Transform targetPose() const override;
    /// The feed platform's true pose with the commissioning target's own registration
    /// (PlantParameters::feedTargetInPlatform).
    Transform feedTargetPose() const override;
    /// Whether a cable (its sagging parabola) passes within clearanceM of the segment.
    bool beamBlocked(const Vec3& fromM, const Vec3& toM, double clearanceM) const override;

    // --- start ---
    /// Power-up at rest in static equilibrium: motor angles zero with the controller
    /// believing the cables' unstretched lengths are `lengthsAtMotorZeroM` (true: plus the
    /// plant's zero offsets), legs at rest with their encoders reading `legLengthsM`, time 0.
    /// The cabin is placed by MacroForwardKinematics on the plant's own parameters (true tower
    /// tops and masses, the cables' mean w and EA), started from `seedPose`, then refined by
    /// Newton on the plant's per-cable model, with the current wind's drag at rest included.
    PlantSettleResult settle(const std::array<double, kCableCount>& lengthsAtMotorZeroM,
                             const Vec6& legLengthsM, const Vec6& seedPose);
    bool settled() const { return settled_; }

    // --- time ---
    /// Advances by dtS (accumulated, so that many short calls lose nothing): as many plant
    /// steps as fit. No effect before settle().
    void step(double dtS);
    /// Plant steps until timeS() reaches `timeS` (to within the step).
    void advanceTo(double timeS);
    double stepS() const { return dt_; }
    int substeps() const { return substeps_; }
    std::int64_t stepCount() const { return steps_; }

    // --- fault hooks (settable at run time) ---
    /// The winch's drive trips: brake, flag, until cleared with false.
    void setWinchFault(int i, bool faulted);
    bool winchFaulted(int i) const;
    /// The leg stops following its reference (holds where it is), with no flag of its own.
    void setLegStuck(int i, bool stuck);
    bool legStuck(int i) const;
    /// Overload trip: |leg force| above legForceLimitN(); the leg brakes until cleared.
    bool legTripped(int i) const;
    void clearLegTrip(int i);
    /// Default: the configured leg maximum force (2670 N). Lower it to provoke an overload.
    void setLegForceLimitN(double limitN) { legForceLimitN_ = limitN; }
    double legForceLimitN() const { return legForceLimitN_; }

    // --- environment ---
    void setWind(const WindSettings& wind) { wind_.setSettings(wind); }
    void setDamping(const DampingSettings& damping);
    double angularDampingNmsPerRad() const { return angularDampingNmsPerRad_; }
    const WindModel& wind() const { return wind_; }

    // --- state ---
    Vec6 cabinPoseVector() const;
    const Vec3& cabinPositionM() const { return position_; }
    const Mat3& cabinRotation() const { return rotation_; }
    const Vec3& cabinVelocityMPerS() const { return velocity_; }
    const Vec3& cabinAngularVelocityRadPerS() const { return omega_; }
    double cableTensionCabinN(int i) const;
    double cableTensionTowerN(int i) const;
    double unstretchedLengthM(int i) const;
    bool cableSlack(int i) const;
    bool cableFailed(int i) const;
    const Vec6& platformPose() const { return platform_.pose(); }
    Transform feedGlobal() const;
    const Vec3& windForceN() const { return windForceN_; }
    PlantSnapshot snapshot() const;
    PlantEnergy energy() const;

    // --- for studies and tests ---
    /// Moves the cabin (e.g. displaced for a free vibration); the cable lengths, legs and
    /// everything else stay as they are.
    void setCabinState(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                       const Vec3& omegaRadPerS);
    /// Static wrench on the cabin placed at (positionM, rotation) at rest, with the cables at
    /// their current lengths, the platform as now and the current wind: force and moment about
    /// the cabin frame origin, global. Zero at equilibrium.
    Vec6 staticWrench(const Vec3& positionM, const Mat3& rotation) const;
    /// Composite spatial inertia about the cabin frame origin, global axes (for [a; alpha]).
    Mat6 massMatrix() const;
    const PlantParameters& parameters() const { return parameters_; }
    const CabinMassModel& massModel() const { return massModel_; }
    const CableSet& cables() const { return cables_; }
    const CableModes& cableModes() const { return modes_; }
    const TowerCompliance& towers() const { return towers_; }
    /// For studies and tests: sets one cable mode's amplitude (m), its velocity kept, and the
    /// forces re-evaluated.
    void setCableModeAmplitude(int cable, int mode, int direction, double amplitudeM);
    /// For studies and tests: displaces a tower top (horizontal, m) and re-evaluates.
    void setTowerOffset(int tower, const Vec3& offsetM);
    const WinchServo& winch(int i) const { return winches_[i]; }
    const LegActuator& leg(int i) const { return legs_[i]; }
    const StewartGeometry& stewartGeometry() const { return geometry_; }
    int platformLoadFailures() const { return platform_.failures(); }

  private:
    void stepOnce();
    void updateMass();
    Vec6 otherWrench(const Vec3& positionM, const Mat3& rotation, const Vec3& velocityMPerS,
                     const Vec3& omegaRadPerS, Vec3* windForceN) const;
    void computeAcceleration();
    /// Cables (catenaries with the towers' motion), their modes and the towers' forces at the
    /// current state: cableForceN_, cableMomentNm_ and the towers' accelerations.
    void evaluateCables();
    /// The cables' static wind load at rest on the cabin (force, moment about positionM) for a
    /// solved CableSet `cables`, and on the tower tops.
    void staticCableWind(const CableSet& cables, const Vec3& positionM, Vec3& forceN,
                         Vec3& momentNm, std::array<Vec3, kCableCount>* towerForceN) const;
    void anchorVelocities(const Vec3& velocityMPerS, const Vec3& omegaRadPerS);
    Vec6 trueLegLengths() const;
    Vec6 legRates() const;
    /// True unstretched length of cable i at this pay-out (zero offset, bedding-in).
    double trueUnstretchedM(int i, double payOutM) const;

    PlantParameters parameters_;
    StewartGeometry geometry_;
    CabinMassModel massModel_;
    CableSet cables_;
    CableModes modes_;
    TowerCompliance towers_;
    // Scratch for the modes (members: no allocation, no large stack frames in the loop).
    std::array<Vec3, kCableCount> anchorsGlobalM_{};
    std::array<Vec3, kCableCount> anchorVelocityMPerS_{};
    std::array<Vec3, kCableCount> towerTopsNowM_{};
    std::array<Vec3, kCableCount> towerForceN_{};
    std::array<double, kCableCount> meanTensionN_{};
    std::array<WinchServo, kCableCount> winches_;
    std::array<LegActuator, kLegCount> legs_;
    PlatformLoad platform_;
    WindModel wind_;
    double dt_ = 1e-3;
    int substeps_ = 2;
    double angularDampingNmsPerRad_ = 0.0;
    double legForceLimitN_ = 0.0;
    double gravityMPerS2_ = 9.80665;

    bool settled_ = false;
    std::int64_t steps_ = 0;
    double targetTimeS_ = 0.0;
    std::array<double, kCableCount> lengthsAtZeroM_{};
    std::array<double, kCableCount> lengthsM_{};  ///< true L0 now

    Vec3 position_ = Vec3::Zero();
    Mat3 rotation_ = Mat3::Identity();
    Vec3 velocity_ = Vec3::Zero();
    Vec3 omega_ = Vec3::Zero();
    Vec3 acceleration_ = Vec3::Zero();
    Vec3 angularAcceleration_ = Vec3::Zero();
    Vec3 cableForceN_ = Vec3::Zero();  ///< last cable evaluation, about position_
    Vec3 cableMomentNm_ = Vec3::Zero();
    Vec3 windForceN_ = Vec3::Zero();

    // Mass properties at the current platform pose (cabin frame).
    RigidInertia rigid_;
    RigidInertia moving_;
    RigidInertia composite_;
    Mat3 inverseInertiaAboutCog_ = Mat3::Identity();
    Vec3 dynamicForceBodyN_ = Vec3::Zero();    ///< platform's dynamic reaction, cabin frame
    Vec3 dynamicMomentBodyNm_ = Vec3::Zero();  ///< about the cabin frame origin
};

}  // namespace m3::sim
