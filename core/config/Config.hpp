#pragma once
// The controller's nominal model of the machine: every parameter of DESIGN §1 with its unit.
// Values are SI internally (m, kg, N, s, rad); the YAML file gives degrees where the key says so.
#include <array>
#include <string>
#include <vector>

#include "core/geometry/Pose.hpp"

namespace m3 {

constexpr int kCableCount = 6;
constexpr int kLegCount = 6;

struct TowerConfig {
    double circleDiameterM = 50.0;
    double heightM = 21.0;         ///< height of the cable exit point (tower top) above ground
    double firstAzimuthDeg = 0.0;  ///< azimuth of tower 1 from global X, towers every 60 deg CCW
    std::array<Vec3, kCableCount> topsM{};  ///< derived: cable exit points in the global frame
};

struct CableConfig {
    double radiusM = 0.00521;
    double massPerLengthKgPerM = 0.14;
    double axialStiffnessN = 8.5e6;  ///< EA
    double minTensionN = 200.0;      ///< T_min: slack margin
    double maxTensionN = 5000.0;     ///< T_max: winch torque / rope working load
};

struct CabinConfig {
    double diameterM = 1.0;
    double massKg = 120.0;
    Vec3 cogM{0.0, 0.0, 0.049};                ///< cabin alone, cabin frame
    std::array<Vec3, kCableCount> anchorsM{};  ///< cable i joins the cabin here (cabin frame)
};

struct StewartConfig {
    double totalMassKg = 37.3;   ///< everything of the platform the cabin carries
    double movingMassKg = 12.0;  ///< feed platform + feed (moves with the platform frame)
    Vec3 movingInertiaKgM2{0.3, 0.3, 0.5};  ///< principal inertia of the moving part about its CoG
    Vec3 movingCogM{0.0, 0.0, -0.05};       ///< moving part's CoG in the platform frame
    double legMassKg = 5.5;                 ///< one electric cylinder
    Vec3 fixedCogM{0.0, 0.0, -0.1};         ///< CoG of the non-moving part in the cabin frame
    double baseJointCircleDiameterM = 0.72;
    double platformJointCircleDiameterM = 0.28;
    double basePairSeparationDeg = 33.0;      ///< central angle between the joints of one base pair
    double platformPairSeparationDeg = 31.0;  ///< same for the platform pairs
    double basePairAzimuthDeg = 0.0;  ///< azimuth of the first base pair's centre (base frame)
    Vec3 baseOriginInCabinM{0.0, 0.0, 0.0};  ///< T_base: the base frame in the cabin frame
    double baseJointZM =
        0.0;  ///< z of the base joints in the base frame (derived: home at mid-stroke)
    double platformJointZM = 0.0;  ///< z of the platform joints in the platform frame
    double actuatorBasicLengthM = 0.1461;
    double strokeM = 0.254;
    double legMinM = 0.0;  ///< joint-to-joint, derived when not given
    double legMaxM = 0.0;
    Vec6 homePose = Vec6::Zero();  ///< platform in the local (base) frame, home
    double taskSphereRadiusM = 0.075;
    double legMaxSpeedMPerS = 0.305;
    double legMaxAccelMPerS2 = 7.7;
    double legMaxForceN = 2670.0;
    double maxJointAngleDeg = 40.0;  ///< universal/spherical joint cone half-angle from home
    double encoderCountsPerM = 8192.0 / 0.005;
    double repeatabilityM = 0.013e-3;
    /// The platform's kinematic calibration (stewart.calibration; `m3ctl calibrate-platform`):
    /// each joint as measured minus the layout's, base joints in the base frame, platform
    /// joints in the platform frame. The base joints are as the tracker's cabin target sees
    /// them, so they also carry the base's and the target's registration on the cabin, and each
    /// leg's homing error lies along its leg. Zero (calibrationGiven false): the layout as drawn.
    bool calibrationGiven = false;
    std::array<Vec3, kLegCount> baseJointCorrectionM = zeroVectors();
    std::array<Vec3, kLegCount> platformJointCorrectionM = zeroVectors();

    void setCalibration(const std::array<Vec3, kLegCount>& baseM,
                        const std::array<Vec3, kLegCount>& platformM) {
        calibrationGiven = true;
        baseJointCorrectionM = baseM;
        platformJointCorrectionM = platformM;
    }
    /// The layout as drawn: no calibration.
    void clearCalibration() {
        calibrationGiven = false;
        baseJointCorrectionM = zeroVectors();
        platformJointCorrectionM = zeroVectors();
    }

    // Eigen's default constructor leaves a vector uninitialised; these must start at zero.
    static std::array<Vec3, kLegCount> zeroVectors() {
        std::array<Vec3, kLegCount> zeros;
        zeros.fill(Vec3::Zero());
        return zeros;
    }
};

struct WinchConfig {
    double drumDiameterM = 0.4;  ///< the bare drum
    double gearRatio = 60.0;
    double encoderPulsesPerRev = 2500.0;
    double maxMotorRpm = 2000.0;
    double ratedTorqueNm = 23.8;
    double ratedPowerW = 5000.0;
    double maxDrumTurns = 20.0;
    /// What one turn pays out: the rope's pitch diameter on the drum (its centre line), drum
    /// plus rope diameter. Derived by the loader when not given; 0 here: the bare drum.
    double windingDiameterM = 0.0;
    double payOutDiameterM() const {
        return windingDiameterM > 0.0 ? windingDiameterM : drumDiameterM;
    }
};

struct TrackerConfig {
    double rateHz = 330.0;
    double positionAccuracyM = 5e-6;
    double orientationAccuracyArcsec = 3.0;
};

struct ReflectorConfig {
    double radiusM = 30.0;         ///< spherical reflector radius R
    double focalRatio = 0.466;     ///< F / R
    Vec3 centreM{0.0, 0.0, 30.0};  ///< O', the reflector's centre of curvature, global frame
    double maxZenithDeg = 40.0;
    /// Radius of the focal sphere, R - F.
    double focalRadiusM() const { return radiusM * (1.0 - focalRatio); }
};

/// Where the telescope stands on the Earth, and how the global frame lies on the ground.
struct SiteConfig {
    double latitudeDeg = 25.0 + 39.0 / 60.0 + 11.0 / 3600.0;    ///< geodetic (WGS84), north +
    double longitudeDeg = 106.0 + 51.0 / 60.0 + 24.0 / 3600.0;  ///< east +
    double heightM = 1000.0;                                    ///< above the WGS84 ellipsoid
    /// Where the coordinates come from.
    std::string source = "Config.hpp default: FAST's published site, 25°39′11″ N 106°51′24″ E";
    /// Azimuth (from north through east) of the global +X axis; 90: X east, Y north, Z up.
    double xAxisAzimuthDeg = 90.0;
};

/// Earth orientation, weather and limits of the sky model (core/sky).
struct SkyConfig {
    double dut1S = 0.0;  ///< UT1 - UTC (IERS Bulletin A), |x| <= 0.9 s
    double polarMotionXArcsec = 0.0;
    double polarMotionYArcsec = 0.0;
    std::string earthOrientationSource = "not set: DUT1 and polar motion taken as 0";
    /// Surface weather for the refraction; without it (weatherGiven false) none is applied.
    bool weatherGiven = false;
    double pressureHpa = 0.0;
    double temperatureC = 0.0;
    double relativeHumidity = 0.0;  ///< 0 .. 1
    /// Observing wavelength: above 100 µm ERFA's refraction is the radio one (21 cm: HI).
    double wavelengthM = 0.21;
    /// Estimate: a spherical dish's sidelobes and the feed's thermal load make observing
    /// closer than about 10 deg to the Sun unwise (no published FAST figure at hand).
    double minSunSeparationDeg = 10.0;
};

/// How the feed moves between observations and how finely a path is checked.
struct ObservingConfig {
    double slewSpeedMPerS = 0.02;    ///< feed slew speed limit (estimate, 50 m model)
    double slewAccelMPerS2 = 0.005;  ///< feed slew acceleration limit (estimate)
    double checkSpacingM = 0.05;     ///< spacing of the workspace check along a feed path
};

/// How the platform cancels the cabin's motion (core/runtime/CabinEstimator, Controller's
/// compensatedCabin, where the analysis is). Defaults: the 50 m model.
enum class DeviationFilterKind {
    LowPass,        ///< H = w^2 / (s + w)^2: follows a step without error, a ramp with lag
    RampFollowing,  ///< H = (w^2 + 2 w s) / (s + w)^2: follows a ramp without lag
};

struct CompensationConfig {
    /// Closed-loop pole frequency of the tracker filter: noise against lag.
    double estimatorBandwidthHz = 5.0;
    /// Corner of the second-order low-pass on the cabin's deviation from its plan: the
    /// compensation's bandwidth, bounded by the platform's reaction on the cabin; 0: none.
    double deviationFilterHz = 0.5;
    DeviationFilterKind deviationFilterKind = DeviationFilterKind::LowPass;
    /// The cabin is predicted this far beyond now: the legs' response delay.
    double predictionLeadS = 0.0074;
};

struct PlannerConfig {
    double thetaMinDeg = -30.0;  ///< bracket the theta search never leaves
    double thetaMaxDeg = 30.0;
    double maxThetaStepDeg = 2.0;      ///< continuity bound between consecutive via points
    double scanStepDeg = 1.0;          ///< coarse scan that brackets the optimum
    double toleranceDeg = 1e-4;        ///< NLopt x tolerance
    double enumerationStepDeg = 0.01;  ///< the paper's baseline grid
    double maxConditionNumber = 1e4;   ///< cond(A) above this is refused as near-singular
    double cabinTiltFraction = 0.35;   ///< share of the feed's tilt taken by the cabin
};

/// Commissioning jogs (core/runtime/Jog*): step sizes, speeds, the deadman and the soft-limit
/// margins the core enforces. Lengths in metres internally (the YAML gives the steps in mm).
struct JogConfig {
    /// Increment step sizes per kind (m), ascending: what the console offers; a request may ask
    /// for any step up to the largest.
    std::vector<double> cableStepsM{0.00001, 0.0001, 0.001, 0.01};
    std::vector<double> legStepsM{0.00001, 0.0001, 0.001, 0.01};
    std::vector<double> cabinStepsM{0.0001, 0.001, 0.01, 0.05};
    std::vector<double> platformStepsM{0.00001, 0.0001, 0.001, 0.01};
    /// Fastest jog per kind; a request's speed is a fraction (0, 1] of it.
    double cableMaxSpeedMPerS = 0.01;
    double legMaxSpeedMPerS = 0.01;
    double cabinMaxSpeedMPerS = 0.005;
    double platformMaxSpeedMPerS = 0.01;
    /// Acceleration of every jog's time law (ramps of continuous jogs, min-jerk peaks).
    double cableAccelMPerS2 = 0.01;
    double legAccelMPerS2 = 0.02;
    double cabinAccelMPerS2 = 0.005;
    double platformAccelMPerS2 = 0.02;
    /// A continuous jog not renewed within this time is stopped by the core.
    double deadmanS = 0.3;
    /// Soft limits: the stroke ends less this (legs), the task sphere less this (platform),
    /// the tension window narrowed by this at both ends (cables, cabin).
    double legMarginM = 0.002;
    double platformMarginM = 0.002;
    double tensionMarginN = 50.0;
    /// How far ahead of a continuous cable or cabin jog its soft limits are checked when it is
    /// pressed (the statics along its way); beyond it the jog stops and is pressed again.
    double continuousRangeM = 0.1;
    /// Spacing of the checked poses along a continuous cabin jog (planner + statics each).
    double cabinCheckSpacingM = 0.005;
};

/// What the supervisor calls a fault beyond the devices' own alarms (core/runtime/SafetyLimits).
struct SupervisionConfig {
    /// Commanded minus measured cable length, per winch.
    double winchFollowingErrorLimitM = 0.005;
    /// Tracker samples farther than this from the estimator's prediction (after a run of
    /// outliers) are never taken as the cabin's motion.
    double trackerJumpLimitM = 0.002;
    /// Largest acceleration of the cabin the jump test allows for over a gap in the data.
    double cabinMaxAccelMPerS2 = 1.0;
    /// The tracker's cabin against the cabin the winch encoders and the statics predict (the
    /// plan at the feed's progress): the model's stated error.
    double trackerMaxDeviationM = 0.08;
    double trackerMaxDeviationRad = 0.1;
    /// How fast that disagreement may change (model error along the path, wind), judged over
    /// trackerDeviationWindowS.
    double trackerMaxDeviationRateMPerS = 0.0005;
    double trackerDeviationWindowS = 4.0;
};

/// Which implementation serves a device (DESIGN §4): the simulators are the default.
enum class DeviceImplementation { Simulator, Hardware };

/// The pulse distribution card and the six winch servo drives behind it.
struct CableDrivesConfig {
    DeviceImplementation implementation = DeviceImplementation::Simulator;
    double channelMaxFrequencyHz = 500e3;        ///< card's output limit per channel (estimate)
    double followingErrorLimitPulses = 12500.0;  ///< drive alarm: shaft this far behind (5 turns)
    double overloadFactor = 1.5;                 ///< overload alarm above rated torque x this ...
    double overloadTimeS = 0.5;                  ///< ... sustained this long
    /// The controller's watchdog: the card not answering, or answering with counters older
    /// than this, is a fault (three 330 Hz cycles).
    double watchdogS = 0.01;
};

/// The networked motion controller of the six legs.
struct StewartControllerConfig {
    DeviceImplementation implementation = DeviceImplementation::Simulator;
    double updateRateHz = 1000.0;           ///< servo/trajectory update of the controller
    double followingErrorLimitM = 0.002;    ///< |reference - length| above this trips all axes
    double overloadFactor = 1.0;            ///< overload above leg_max_force_N x this ...
    double overloadTimeS = 0.1;             ///< ... sustained this long
    double streamTimeoutS = 0.05;           ///< no setpoint for this long: hold and flag
    double homingSpeedMPerS = 0.02;         ///< speed towards the retracted end switch
    std::string address = "192.168.10.20";  ///< hardware only
    int port = 5001;                        ///< hardware only
    /// The controller's watchdog: no answer, or feedback older than this, is a fault.
    double watchdogS = 0.01;
};

/// The laser tracker (its rate and accuracy are the tracker: section's).
struct PoseTrackerConfig {
    DeviceImplementation implementation = DeviceImplementation::Simulator;
    double latencyS = 0.004;  ///< nominal delivery latency, measurement to availability
    std::string address = "192.168.10.30";  ///< hardware only
    int port = 700;                         ///< hardware only
    /// The controller's watchdog: no accepted measurement newer than this (the estimator
    /// predicts through shorter gaps) holds the machine.
    double watchdogS = 0.05;
};

struct DevicesConfig {
    CableDrivesConfig cableDrives;
    StewartControllerConfig stewartController;
    PoseTrackerConfig poseTracker;
};

struct Config {
    std::string name = "fast50m";
    std::string sourcePath;  ///< file it was loaded from
    double gravityMPerS2 = 9.80665;
    TowerConfig towers;
    CableConfig cable;
    CabinConfig cabin;
    StewartConfig stewart;
    WinchConfig winch;
    TrackerConfig tracker;
    ReflectorConfig reflector;
    SiteConfig site;
    PlannerConfig planner;
    SupervisionConfig supervision;
    DevicesConfig devices;
    SkyConfig sky;
    ObservingConfig observing;
    JogConfig jog;
    CompensationConfig compensation;

    double cableWeightNPerM() const { return cable.massPerLengthKgPerM * gravityMPerS2; }
    /// Everything the cables carry: cabin plus the whole Stewart platform at home.
    double suspendedMassKg() const { return cabin.massKg + stewart.totalMassKg; }
    /// Centre of gravity of the suspended mass in the cabin frame (platform at home).
    Vec3 suspendedCogM() const;
};

}  // namespace m3
