#pragma once
// The plant's own configuration section: how the simulated machine differs from the nominal
// model (standard deviations of its errors), wind, damping, the drives' servo loops and the
// integration step. These are the "real world's" settings; the controller never reads them.
// Defaults follow the magnitudes of DESIGN §3.10; values that neither DESIGN nor the paper
// give are marked "estimate" with how they were reached. SI units unless a name says otherwise.
#include <string>

namespace m3::sim {

/// Standard deviations of the machine's differences from the nominal model (DESIGN §3.10).
/// Every error is drawn from a normal distribution (see PlantParameters::draw).
struct PlantErrorSettings {
    double cableWeightSigmaFraction = 0.03;     ///< w of each cable, relative
    double cableStiffnessSigmaFraction = 0.05;  ///< EA of each cable, relative
    double towerTopSigmaM = 0.01;               ///< survey error of each tower top, per axis
    double drumRadiusSigmaFraction = 0.001;     ///< each winch's drum radius, relative
    double cabinMassSigmaFraction = 0.02;       ///< the cabin's mass (not the platform's)
    double cogOffsetSigmaM = 0.01;              ///< the cabin's centre of gravity, per axis
    double winchZeroOffsetSigmaM = 0.01;        ///< cable length at encoder zero (homing error)
    double legZeroOffsetSigmaM = 0.05e-3;       ///< leg length at its encoder zero

    // Drawn after the fields above (PlantParameters::draw keeps the older draws' order).
    /// Each base and platform joint's position, per axis (joint machining and assembly).
    double stewartJointSigmaM = 0.1e-3;
    /// The Stewart base frame's pose in the cabin frame: translation per axis, rotation per axis.
    double baseRegistrationSigmaM = 0.1e-3;
    double baseRegistrationSigmaDeg = 0.01;
    /// The tracker target's frame in the cabin frame (the controller takes them as one).
    double targetRegistrationSigmaM = 0.1e-3;
    double targetRegistrationSigmaDeg = 0.01;
    /// The rope winds on its centre line, the drum radius plus this (the rope's radius on a
    /// single grooved layer). Not an error draw: the machine's geometry (seed 0 leaves it out).
    double windingRadiusOffsetM = 0.00521;
    /// Winding radius bias shared by all winches (groove depth, rope diameter tolerance,
    /// flattening under tension), relative. The per-winch spread is drumRadiusSigmaFraction.
    double windingRadiusBiasSigmaFraction = 0.003;
    /// Rope modulus (EA) bias shared by all cables, relative; cableStiffnessSigmaFraction is
    /// the per-cable spread on top.
    double ropeModulusBiasSigmaFraction = 0.1;
    /// Permanent (bedding-in, constructional) strain of each cable since its lengths were
    /// calibrated: normal, mean and sigma, clamped at zero.
    double beddingInStrainMean = 0.0002;
    double beddingInStrainSigma = 0.0001;
    /// The commissioning target's seat on the feed platform (kinematic calibration only):
    /// translation per axis, rotation per axis. Drawn after everything above.
    double feedTargetRegistrationSigmaM = 0.05e-3;
    double feedTargetRegistrationSigmaDeg = 0.005;
};

/// Mean wind plus turbulence (Kaimal-like, first-order filtered white noise per component).
struct WindSettings {
    double meanSpeedMPerS = 0.0;
    /// Azimuth (from global X towards Y) the wind blows *towards*.
    double towardsAzimuthDeg = 0.0;
    /// sigma_u / mean speed of the along-wind component. The cross-wind and vertical
    /// components have 0.8 and 0.5 of sigma_u (IEC 61400-1 Kaimal ratios).
    double turbulenceIntensity = 0.15;
    /// Along-wind integral length scale L_u; the gust time scale is L_u / mean speed.
    /// Estimate: IEC 61400-1 Kaimal, L_u = 8.1 * 0.7 z at z = 15 m (the cabin's height), 85 m.
    /// Cross-wind and vertical scales are 1/3 and 0.08 of it (IEC: 2.7 and 0.66 against 8.1).
    double integralLengthScaleM = 85.0;
    double airDensityKgPerM3 = 1.225;  ///< standard sea-level air
    /// Estimate: 1.0 with the projected area pi r^2 gives DESIGN §3.10's 0.7 N at 1.2 m/s.
    double dragCoefficient = 1.0;
    /// Projected area of the cabin; 0 means pi r^2 of the cabin's diameter.
    double dragAreaM2 = 0.0;
    /// Height of the centre of pressure above the cabin frame origin (on the cabin axis).
    /// Estimate: centroid of the hemisphere's side silhouette, 4 r / (3 pi) = 0.212 m at r = 0.5 m.
    double centreOfPressureHeightM = 0.212;
    /// Gust spectrum: 0 first-order (one Ornstein-Uhlenbeck process per component, falls as
    /// f^-2), 1 Kaimal (IEC 61400-1, f^(-5/3); GustSpectrum.hpp). Same sigma and integral scale.
    int gustSpectrum = 0;
};

/// Transverse dynamics of the cables on top of the quasi-static catenary (CableModes.hpp).
struct CableDynamicsSettings {
    /// String modes per cable and direction (in and out of the cable's plane): 0 massless
    /// quasi-static cables (no wind on them), 1 or 2.
    int modes = 0;
    /// Estimate: steel spiral strand at small amplitude, 0.1-1 % of critical (interwire
    /// friction); 0.5 % taken. Aerodynamic damping comes on top from the drag.
    double structuralDampingRatio = 0.005;
    /// Drag coefficient of the strand against the wind normal to it (cross-flow principle).
    /// EN 1991-1-4 sec. 7.9.2 (fig. 7.28): circular cylinder below Re = 2e5, c_f,0 = 1.2 (the
    /// 50 m model's 10 mm strand at 1-8 m/s: Re = 700-5600).
    double dragCoefficient = 1.2;
};

/// First bending mode of each tower top in the horizontal plane (TowerCompliance.hpp).
struct TowerSettings {
    double modalMassKg = 400.0;
    /// 0: rigid towers.
    double naturalFrequencyHz = 0.0;
    double dampingRatio = 0.01;
};

/// Structural damping: the only dissipation besides aerodynamic drag.
struct DampingSettings {
    /// Dashpot along each cable's chord (N s/m): force c * d(chord)/dt. Estimate: a damping
    /// ratio of about 1 % in the cabin's slowest mode at the zenith of the 50 m model (0.8 %;
    /// 1-3 % in the faster modes; PlantModes::dampingRatios), usual for steel-rope structures.
    double cableChordNsPerM = 150.0;
    /// Angular dashpot on the cabin (N m s/rad), e.g. air and joint friction. Small.
    double angularNmsPerRad = 2.0;
};

/// Position-mode servo drive of one winch (motor side).
struct WinchServoSettings {
    double naturalFrequencyHz = 8.0;  ///< estimate: position loop of a drive on a big drum
    double dampingRatio = 0.8;
    /// Peak torque / rated torque: the torque limit of the drive. AC servos: typically 3.
    double peakTorqueFactor = 3.0;
    /// Estimate: rotor of a 5 kW 2000 rpm servo (~0.0095 kg m^2) plus reducer and the drum
    /// (about 40 kg at r = 0.2 m: 0.8 kg m^2 / 60^2) seen at the motor.
    double inertiaAtMotorKgM2 = 0.012;
};

/// Electric cylinder behind the motion controller (per leg).
struct LegServoSettings {
    double naturalFrequencyHz = 30.0;  ///< DESIGN: "a few tens of Hz"
    double dampingRatio = 0.7;
};

/// Fixed-step integration (see Plant.hpp for why these values).
struct PlantTimingSettings {
    double stepS = 1e-3;  ///< plant step: drives, legs, platform, wind
    int substeps = 1;     ///< Störmer-Verlet substeps of the cabin on its cables per plant step
    /// A reference keeps advancing at its rate for at most this long after the last
    /// set*Reference call, then holds (a pulse train or a position stream that stopped).
    double referenceExtrapolationS = 0.05;
};

struct PlantSettings {
    PlantErrorSettings errors;
    WindSettings wind;
    DampingSettings damping;
    CableDynamicsSettings cables;
    TowerSettings towers;
    WinchServoSettings winchServo;
    LegServoSettings legServo;
    PlantTimingSettings timing;

    /// Empty when every field is in range; otherwise the first bad field with its value and
    /// allowed range, e.g. "plant.timing.step_s: 0.5 not in [1e-05, 0.01]".
    std::string validate() const;
};

}  // namespace m3::sim
