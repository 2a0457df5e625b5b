#include "core/config/ConfigSchema.hpp"

#include <algorithm>
#include <cmath>

#include "core/config/NumberText.hpp"

namespace m3::config_schema {

bool Range::contains(double value) const {
    const bool aboveLo = loBound == Bound::Inclusive ? value >= lo : value > lo;
    const bool belowHi = hiBound == Bound::Inclusive ? value <= hi : value < hi;
    return aboveLo && belowHi;
}

std::string Range::describe() const {
    const std::string lower = (loBound == Bound::Inclusive ? "≥ " : "> ") + formatNumber(lo);
    const std::string upper = (hiBound == Bound::Inclusive ? "≤ " : "< ") + formatNumber(hi);
    // An infinite bound is no bound: numbers must be finite anyway.
    const bool lowerBound = !std::isinf(lo);
    const bool upperBound = !std::isinf(hi);
    if (lowerBound && upperBound) return lower + " and " + upper;
    if (lowerBound) return "finite, " + lower;
    if (upperBound) return "finite, " + upper;
    return "any finite number";
}

bool SectionSpec::required() const {
    if (opaque || markGiven != nullptr) return false;
    return std::any_of(fields.begin(), fields.end(),
                       [](const FieldSpec& f) { return f.presence == Presence::Required; });
}

namespace {

/// > 0 and ≤ hi: masses, lengths, rates.
constexpr Range positiveUpTo(double hi) {
    return {0.0, Bound::Exclusive, hi, Bound::Inclusive};
}
/// lo ≤ x ≤ hi.
constexpr Range closed(double lo, double hi) {
    return {lo, Bound::Inclusive, hi, Bound::Inclusive};
}
/// lo < x < hi.
constexpr Range open(double lo, double hi) {
    return {lo, Bound::Exclusive, hi, Bound::Exclusive};
}

// Bounds are physical sanity limits wide enough for the 50 m model and full-scale FAST alike;
// they catch unit slips (mm for m, rad for deg) and sign errors, not design choices.
constexpr Range kAzimuthDeg = closed(-360.0, 360.0);
constexpr Range kCabinFrameM = closed(-100.0, 100.0);  // positions inside a cabin-sized body

/// The degree value whose conversion back to radians gives exactly `rad`, shortest text first,
/// so that configToYaml round-trips the home rotation bit for bit.
double degreesForExactRadians(double rad) {
    const double nearest = radToDeg(rad);
    const auto exact = [rad](double deg) {
        const double back = degToRad(deg);
        return back == rad && std::signbit(back) == std::signbit(rad);
    };
    double best = nearest;
    std::size_t bestLength = exact(nearest) ? formatNumber(nearest).size() : 0;
    double candidate = nearest;
    for (int step = 0; step < 8; ++step) candidate = std::nextafter(candidate, -HUGE_VAL);
    for (int step = 0; step <= 16; ++step, candidate = std::nextafter(candidate, HUGE_VAL)) {
        if (!exact(candidate)) continue;
        const std::size_t length = formatNumber(candidate).size();
        if (bestLength == 0 || length < bestLength) {
            best = candidate;
            bestLength = length;
        }
    }
    return best;
}

#define M3_NUMBER(expr)                                                                        \
    Access<double> {                                                                           \
        [](const Config& c) { return c.expr; }, [](Config& c, const double& v) { c.expr = v; } \
    }
#define M3_VEC3(expr)                                    \
    Access<Vec3> {                                       \
        [](const Config& c) -> Vec3 { return c.expr; },  \
            [](Config& c, const Vec3& v) { c.expr = v; } \
    }

// A list given in millimetres, held in metres.
#define M3_MM_LIST(expr)                                               \
    Access<NumberList> {                                               \
        [](const Config& c) -> NumberList {                            \
            NumberList out;                                            \
            for (const double v : c.expr) out.push_back(v * 1e3);      \
            return out;                                                \
        },                                                             \
            [](Config& c, const NumberList& v) {                       \
                c.expr.clear();                                        \
                for (const double mm : v) c.expr.push_back(mm * 1e-3); \
            }                                                          \
    }
#define M3_MM(expr)                                               \
    Access<double> {                                              \
        [](const Config& c) { return c.expr * 1e3; },             \
            [](Config& c, const double& v) { c.expr = v * 1e-3; } \
    }

#define M3_TEXT(expr)                                           \
    Access<std::string> {                                       \
        [](const Config& c) -> std::string { return c.expr; },  \
            [](Config& c, const std::string& v) { c.expr = v; } \
    }
#define M3_PORT(expr)                                                        \
    Access<double> {                                                         \
        [](const Config& c) { return static_cast<double>(c.expr); },         \
            [](Config& c, const double& v) { c.expr = static_cast<int>(v); } \
    }
#define M3_IMPLEMENTATION(expr)                                                         \
    Access<std::string> {                                                               \
        [](const Config& c) -> std::string { return implementationName(c.expr); },      \
            [](Config& c, const std::string& v) { c.expr = implementationFromName(v); } \
    }

const std::vector<std::string> kImplementations{"simulator", "hardware"};
const std::vector<std::string> kDeviationFilterKinds{"low_pass", "ramp_following"};

std::string implementationName(DeviceImplementation implementation) {
    return implementation == DeviceImplementation::Hardware ? "hardware" : "simulator";
}

/// The loader admits only the spellings of kImplementations.
DeviceImplementation implementationFromName(const std::string& name) {
    return name == "hardware" ? DeviceImplementation::Hardware : DeviceImplementation::Simulator;
}

std::vector<SectionSpec> buildSchema() {
    using P = Presence;
    return {
        {"",
         {
             {"name",
              Access<std::string>{[](const Config& c) { return c.name; },
                                  [](Config& c, const std::string& v) { c.name = v; }},
              {}},
             // Earth's surface gravity lies between 9.76 and 9.84 m/s^2 everywhere.
             {"gravity_m_s2", M3_NUMBER(gravityMPerS2), closed(9.7, 9.9), P::Optional},
         }},
        {"towers",
         {
             {"circle_diameter_m", M3_NUMBER(towers.circleDiameterM), positiveUpTo(5000.0)},
             {"height_m", M3_NUMBER(towers.heightM), positiveUpTo(1000.0)},
             {"first_azimuth_deg", M3_NUMBER(towers.firstAzimuthDeg), kAzimuthDeg},
         }},
        {"cable",
         {
             {"radius_m", M3_NUMBER(cable.radiusM), positiveUpTo(0.5)},
             {"mass_per_length_kg_per_m", M3_NUMBER(cable.massPerLengthKgPerM),
              positiveUpTo(100.0)},
             {"axial_stiffness_N", M3_NUMBER(cable.axialStiffnessN), positiveUpTo(1e11)},
             {"min_tension_N", M3_NUMBER(cable.minTensionN), positiveUpTo(1e8)},
             {"max_tension_N", M3_NUMBER(cable.maxTensionN), positiveUpTo(1e8)},
         }},
        {"cabin",
         {
             {"diameter_m", M3_NUMBER(cabin.diameterM), positiveUpTo(100.0)},
             {"mass_kg", M3_NUMBER(cabin.massKg), positiveUpTo(1e6)},
             {"cog_m", M3_VEC3(cabin.cogM), kCabinFrameM},
             {"anchors_m",
              Access<Triples>{[](const Config& c) { return c.cabin.anchorsM; },
                              [](Config& c, const Triples& v) { c.cabin.anchorsM = v; }},
              kCabinFrameM},
         }},
        {"stewart",
         {
             {"total_mass_kg", M3_NUMBER(stewart.totalMassKg), positiveUpTo(1e6)},
             {"moving_mass_kg", M3_NUMBER(stewart.movingMassKg), positiveUpTo(1e6)},
             {"moving_inertia_kg_m2", M3_VEC3(stewart.movingInertiaKgM2), positiveUpTo(1e8)},
             {"moving_cog_m", M3_VEC3(stewart.movingCogM), kCabinFrameM},
             {"leg_mass_kg", M3_NUMBER(stewart.legMassKg), positiveUpTo(1e5)},
             {"fixed_cog_m", M3_VEC3(stewart.fixedCogM), kCabinFrameM},
             {"base_joint_circle_diameter_m", M3_NUMBER(stewart.baseJointCircleDiameterM),
              positiveUpTo(100.0)},
             {"platform_joint_circle_diameter_m", M3_NUMBER(stewart.platformJointCircleDiameterM),
              positiveUpTo(100.0)},
             // Pairs are 120 deg apart, so the joints of one pair must be closer than that.
             {"base_pair_separation_deg", M3_NUMBER(stewart.basePairSeparationDeg),
              open(0.0, 120.0)},
             {"platform_pair_separation_deg", M3_NUMBER(stewart.platformPairSeparationDeg),
              open(0.0, 120.0)},
             {"base_pair_azimuth_deg", M3_NUMBER(stewart.basePairAzimuthDeg), kAzimuthDeg},
             {"base_origin_in_cabin_m", M3_VEC3(stewart.baseOriginInCabinM), kCabinFrameM},
             {"base_joint_z_m", M3_NUMBER(stewart.baseJointZM), kCabinFrameM},
             {"platform_joint_z_m", M3_NUMBER(stewart.platformJointZM), kCabinFrameM},
             {"actuator_basic_length_m", M3_NUMBER(stewart.actuatorBasicLengthM),
              positiveUpTo(100.0)},
             {"stroke_m", M3_NUMBER(stewart.strokeM), positiveUpTo(100.0)},
             {"leg_min_m", M3_NUMBER(stewart.legMinM), positiveUpTo(300.0), P::Derived},
             {"leg_max_m", M3_NUMBER(stewart.legMaxM), positiveUpTo(300.0), P::Derived},
             {"home_position_m",
              Access<Vec3>{[](const Config& c) -> Vec3 { return c.stewart.homePose.head<3>(); },
                           [](Config& c, const Vec3& v) { c.stewart.homePose.head<3>() = v; }},
              kCabinFrameM},
             // X-Y-Z Euler angles (psi, phi, theta); within +-90 deg they are unambiguous.
             {"home_rotation_deg",
              Access<Vec3>{[](const Config& c) -> Vec3 {
                               const Vec3 rad = c.stewart.homePose.tail<3>();
                               return {degreesForExactRadians(rad.x()),
                                       degreesForExactRadians(rad.y()),
                                       degreesForExactRadians(rad.z())};
                           },
                           [](Config& c, const Vec3& deg) {
                               c.stewart.homePose.tail<3>() =
                                   Vec3(degToRad(deg.x()), degToRad(deg.y()), degToRad(deg.z()));
                           }},
              closed(-90.0, 90.0)},
             {"task_sphere_radius_m", M3_NUMBER(stewart.taskSphereRadiusM), positiveUpTo(100.0)},
             {"leg_max_speed_m_per_s", M3_NUMBER(stewart.legMaxSpeedMPerS), positiveUpTo(100.0)},
             {"leg_max_accel_m_per_s2", M3_NUMBER(stewart.legMaxAccelMPerS2), positiveUpTo(1000.0)},
             {"leg_max_force_N", M3_NUMBER(stewart.legMaxForceN), positiveUpTo(1e8)},
             {"max_joint_angle_deg", M3_NUMBER(stewart.maxJointAngleDeg), open(0.0, 90.0)},
             {"encoder_counts_per_m", M3_NUMBER(stewart.encoderCountsPerM), positiveUpTo(1e12)},
             {"repeatability_m", M3_NUMBER(stewart.repeatabilityM), positiveUpTo(0.1)},
         }},
        // The platform's kinematic calibration (m3ctl calibrate-platform): absent, the layout
        // as drawn; given, both lists. A correction beyond 5 mm is no calibration but a
        // different machine (the joints' build tolerance is about 0.1 mm).
        {"stewart.calibration",
         {
             {"base_joint_corrections_m",
              Access<Triples>{
                  [](const Config& c) { return c.stewart.baseJointCorrectionM; },
                  [](Config& c, const Triples& v) { c.stewart.baseJointCorrectionM = v; }},
              closed(-0.005, 0.005)},
             {"platform_joint_corrections_m",
              Access<Triples>{
                  [](const Config& c) { return c.stewart.platformJointCorrectionM; },
                  [](Config& c, const Triples& v) { c.stewart.platformJointCorrectionM = v; }},
              closed(-0.005, 0.005)},
         },
         false,
         [](Config& c) { c.stewart.calibrationGiven = true; },
         [](const Config& c) { return c.stewart.calibrationGiven; }},
        {"winch",
         {
             {"drum_diameter_m", M3_NUMBER(winch.drumDiameterM), positiveUpTo(20.0)},
             // Written as what one turn pays out (a Config built in code may leave it 0).
             {"winding_diameter_m",
              Access<double>{[](const Config& c) { return c.winch.payOutDiameterM(); },
                             [](Config& c, const double& v) { c.winch.windingDiameterM = v; }},
              positiveUpTo(20.0), P::Optional},
             {"gear_ratio", M3_NUMBER(winch.gearRatio), positiveUpTo(1e5)},
             {"encoder_pulses_per_rev", M3_NUMBER(winch.encoderPulsesPerRev), closed(1.0, 1e9),
              P::Required, true},
             {"max_motor_rpm", M3_NUMBER(winch.maxMotorRpm), positiveUpTo(1e5)},
             {"rated_torque_Nm", M3_NUMBER(winch.ratedTorqueNm), positiveUpTo(1e7)},
             {"rated_power_W", M3_NUMBER(winch.ratedPowerW), positiveUpTo(1e8)},
             {"max_drum_turns", M3_NUMBER(winch.maxDrumTurns), positiveUpTo(1e4)},
         }},
        {"tracker",
         {
             {"rate_hz", M3_NUMBER(tracker.rateHz), positiveUpTo(1e5)},
             {"position_accuracy_m", M3_NUMBER(tracker.positionAccuracyM), positiveUpTo(1.0)},
             {"orientation_accuracy_arcsec", M3_NUMBER(tracker.orientationAccuracyArcsec),
              positiveUpTo(3600.0)},
         }},
        {"reflector",
         {
             {"radius_m", M3_NUMBER(reflector.radiusM), positiveUpTo(1e4)},
             {"focal_ratio", M3_NUMBER(reflector.focalRatio), open(0.0, 1.0)},
             {"centre_m", M3_VEC3(reflector.centreM), closed(-1e4, 1e4)},
             {"max_zenith_deg", M3_NUMBER(reflector.maxZenithDeg), open(0.0, 90.0)},
         }},
        {"site",
         {
             {"latitude_deg", M3_NUMBER(site.latitudeDeg), closed(-90.0, 90.0)},
             {"longitude_deg", M3_NUMBER(site.longitudeDeg), closed(-180.0, 360.0)},
             // Dead Sea shore to the highest observatories.
             {"height_m", M3_NUMBER(site.heightM), closed(-500.0, 6000.0)},
             {"source", M3_TEXT(site.source), {}},
             {"x_axis_azimuth_deg", M3_NUMBER(site.xAxisAzimuthDeg), kAzimuthDeg, P::Optional},
         }},
        {"planner",
         {
             {"theta_min_deg", M3_NUMBER(planner.thetaMinDeg), closed(-180.0, 180.0), P::Optional},
             {"theta_max_deg", M3_NUMBER(planner.thetaMaxDeg), closed(-180.0, 180.0), P::Optional},
             {"max_theta_step_deg", M3_NUMBER(planner.maxThetaStepDeg), positiveUpTo(360.0),
              P::Optional},
             {"scan_step_deg", M3_NUMBER(planner.scanStepDeg), positiveUpTo(360.0), P::Optional},
             {"tolerance_deg", M3_NUMBER(planner.toleranceDeg), positiveUpTo(1.0), P::Optional},
             {"enumeration_step_deg", M3_NUMBER(planner.enumerationStepDeg), positiveUpTo(10.0),
              P::Optional},
             {"max_condition_number", M3_NUMBER(planner.maxConditionNumber), closed(1.0, 1e16),
              P::Optional},
             {"cabin_tilt_fraction", M3_NUMBER(planner.cabinTiltFraction), closed(0.0, 1.0),
              P::Optional},
         }},
        // The supervisor's own thresholds (SafetyLimits); every one has a default.
        {"supervision",
         {
             {"winch_following_error_limit_m", M3_NUMBER(supervision.winchFollowingErrorLimitM),
              positiveUpTo(10.0), P::Optional},
             {"tracker_jump_limit_m", M3_NUMBER(supervision.trackerJumpLimitM), positiveUpTo(10.0),
              P::Optional},
             {"cabin_max_accel_m_per_s2", M3_NUMBER(supervision.cabinMaxAccelMPerS2),
              positiveUpTo(1000.0), P::Optional},
             {"tracker_max_deviation_m", M3_NUMBER(supervision.trackerMaxDeviationM),
              positiveUpTo(100.0), P::Optional},
             {"tracker_max_deviation_rad", M3_NUMBER(supervision.trackerMaxDeviationRad),
              positiveUpTo(3.0), P::Optional},
             {"tracker_max_deviation_rate_m_per_s",
              M3_NUMBER(supervision.trackerMaxDeviationRateMPerS), positiveUpTo(10.0), P::Optional},
             {"tracker_deviation_window_s", M3_NUMBER(supervision.trackerDeviationWindowS),
              closed(0.1, 600.0), P::Optional},
         }},
        // The sky model's Earth orientation, weather and limits (core/sky); all optional.
        {"sky",
         {
             // IERS keeps |UT1 - UTC| below 0.9 s by its leap seconds.
             {"dut1_s", M3_NUMBER(sky.dut1S), closed(-0.9, 0.9), P::Optional},
             // The pole wanders within about 0.5 arcsec of its mean.
             {"polar_motion_x_arcsec", M3_NUMBER(sky.polarMotionXArcsec), closed(-1.0, 1.0),
              P::Optional},
             {"polar_motion_y_arcsec", M3_NUMBER(sky.polarMotionYArcsec), closed(-1.0, 1.0),
              P::Optional},
             {"earth_orientation_source", M3_TEXT(sky.earthOrientationSource), {}, P::Optional},
             // Must exceed 100 µm (cross-checked: ERFA's radio refraction model); the upper bound
             // is the longest wavelength a FAST-type dish observes with margin.
             {"wavelength_m", M3_NUMBER(sky.wavelengthM), positiveUpTo(100.0), P::Optional},
             {"min_sun_separation_deg", M3_NUMBER(sky.minSunSeparationDeg), closed(0.0, 90.0),
              P::Optional},
         }},
        // Surface weather: absent, no refraction; given, all three.
        {"sky.weather",
         {
             // From high mountain sites (about 500 hPa at 5.5 km) to the deepest valleys.
             {"pressure_hpa", M3_NUMBER(sky.pressureHpa), closed(300.0, 1100.0)},
             {"temperature_c", M3_NUMBER(sky.temperatureC), closed(-60.0, 60.0)},
             {"relative_humidity", M3_NUMBER(sky.relativeHumidity), closed(0.0, 1.0)},
         },
         false,
         [](Config& c) { c.sky.weatherGiven = true; },
         [](const Config& c) { return c.sky.weatherGiven; }},
        // The compensation's filter and prediction (core/runtime/CabinEstimator.hpp).
        {"compensation",
         {
             // Below 0.1 Hz the cabin's slowest modes pass uncompensated; above a third of the
             // 330 Hz tracker rate the filter has too few samples per time constant.
             {"estimator_bandwidth_hz", M3_NUMBER(compensation.estimatorBandwidthHz),
              closed(0.1, 100.0), P::Optional},
             {"deviation_filter_hz", M3_NUMBER(compensation.deviationFilterHz), closed(0.0, 100.0),
              P::Optional},
             {"deviation_filter_kind",
              Access<std::string>{[](const Config& c) -> std::string {
                                      return c.compensation.deviationFilterKind ==
                                                     DeviationFilterKind::RampFollowing
                                                 ? "ramp_following"
                                                 : "low_pass";
                                  },
                                  [](Config& c, const std::string& v) {
                                      c.compensation.deviationFilterKind =
                                          v == "ramp_following" ? DeviationFilterKind::RampFollowing
                                                                : DeviationFilterKind::LowPass;
                                  }},
              {},
              P::Optional,
              false,
              kDeviationFilterKinds},
             // Up to the estimator's horizon (50 ms): beyond it predictions are held.
             {"prediction_lead_s", M3_NUMBER(compensation.predictionLeadS), closed(0.0, 0.05),
              P::Optional},
         }},
        {"observing",
         {
             {"slew_speed_m_per_s", M3_NUMBER(observing.slewSpeedMPerS), positiveUpTo(10.0),
              P::Optional},
             {"slew_accel_m_per_s2", M3_NUMBER(observing.slewAccelMPerS2), positiveUpTo(10.0),
              P::Optional},
             {"check_spacing_m", M3_NUMBER(observing.checkSpacingM), positiveUpTo(10.0),
              P::Optional},
         }},
        // Commissioning jogs (core/runtime/Jog*); every field has a default.
        {"jog",
         {
             // From a micrometre (below the legs' 0.6 µm count only by rounding) to a metre.
             {"cable_steps_mm", M3_MM_LIST(jog.cableStepsM), closed(0.001, 1000.0), P::Optional},
             {"leg_steps_mm", M3_MM_LIST(jog.legStepsM), closed(0.001, 1000.0), P::Optional},
             {"cabin_steps_mm", M3_MM_LIST(jog.cabinStepsM), closed(0.001, 1000.0), P::Optional},
             {"platform_steps_mm", M3_MM_LIST(jog.platformStepsM), closed(0.001, 1000.0),
              P::Optional},
             {"cable_max_speed_m_per_s", M3_NUMBER(jog.cableMaxSpeedMPerS), positiveUpTo(10.0),
              P::Optional},
             {"leg_max_speed_m_per_s", M3_NUMBER(jog.legMaxSpeedMPerS), positiveUpTo(10.0),
              P::Optional},
             {"cabin_max_speed_m_per_s", M3_NUMBER(jog.cabinMaxSpeedMPerS), positiveUpTo(10.0),
              P::Optional},
             {"platform_max_speed_m_per_s", M3_NUMBER(jog.platformMaxSpeedMPerS),
              positiveUpTo(10.0), P::Optional},
             {"cable_accel_m_per_s2", M3_NUMBER(jog.cableAccelMPerS2), positiveUpTo(100.0),
              P::Optional},
             {"leg_accel_m_per_s2", M3_NUMBER(jog.legAccelMPerS2), positiveUpTo(100.0),
              P::Optional},
             {"cabin_accel_m_per_s2", M3_NUMBER(jog.cabinAccelMPerS2), positiveUpTo(100.0),
              P::Optional},
             {"platform_accel_m_per_s2", M3_NUMBER(jog.platformAccelMPerS2), positiveUpTo(100.0),
              P::Optional},
             // Above a 330 Hz cycle's few milliseconds, below what a person would call a stop.
             {"deadman_s", M3_NUMBER(jog.deadmanS), closed(0.02, 5.0), P::Optional},
             {"leg_margin_mm", M3_MM(jog.legMarginM), closed(0.0, 100.0), P::Optional},
             {"platform_margin_mm", M3_MM(jog.platformMarginM), closed(0.0, 100.0), P::Optional},
             {"tension_margin_n", M3_NUMBER(jog.tensionMarginN), closed(0.0, 1e7), P::Optional},
             {"continuous_range_m", M3_NUMBER(jog.continuousRangeM), closed(0.001, 10.0),
              P::Optional},
             {"cabin_check_spacing_m", M3_NUMBER(jog.cabinCheckSpacingM), closed(0.0005, 1.0),
              P::Optional},
         }},
        {"devices.cable_drives",
         {
             {"implementation",
              M3_IMPLEMENTATION(devices.cableDrives.implementation),
              {},
              P::Optional,
              false,
              kImplementations},
             // The card's own limit; the winch motor (2000 rpm) needs only 83.3 kHz.
             {"channel_max_frequency_hz", M3_NUMBER(devices.cableDrives.channelMaxFrequencyHz),
              positiveUpTo(1e8), P::Optional},
             {"following_error_limit_pulses",
              M3_NUMBER(devices.cableDrives.followingErrorLimitPulses), closed(1.0, 1e9),
              P::Optional, true},
             {"overload_factor", M3_NUMBER(devices.cableDrives.overloadFactor), closed(0.1, 10.0),
              P::Optional},
             {"overload_time_s", M3_NUMBER(devices.cableDrives.overloadTimeS), closed(0.0, 60.0),
              P::Optional},
             {"watchdog_s", M3_NUMBER(devices.cableDrives.watchdogS), closed(1e-4, 10.0),
              P::Optional},
         }},
        {"devices.stewart_controller",
         {
             {"implementation",
              M3_IMPLEMENTATION(devices.stewartController.implementation),
              {},
              P::Optional,
              false,
              kImplementations},
             {"update_rate_hz", M3_NUMBER(devices.stewartController.updateRateHz), closed(1.0, 1e5),
              P::Optional},
             {"following_error_limit_m", M3_NUMBER(devices.stewartController.followingErrorLimitM),
              positiveUpTo(1.0), P::Optional},
             {"overload_factor", M3_NUMBER(devices.stewartController.overloadFactor),
              closed(0.1, 10.0), P::Optional},
             {"overload_time_s", M3_NUMBER(devices.stewartController.overloadTimeS),
              closed(0.0, 60.0), P::Optional},
             {"stream_timeout_s", M3_NUMBER(devices.stewartController.streamTimeoutS),
              positiveUpTo(60.0), P::Optional},
             {"homing_speed_m_per_s", M3_NUMBER(devices.stewartController.homingSpeedMPerS),
              positiveUpTo(100.0), P::Optional},
             {"watchdog_s", M3_NUMBER(devices.stewartController.watchdogS), closed(1e-4, 10.0),
              P::Optional},
             {"address", M3_TEXT(devices.stewartController.address), {}, P::Optional},
             {"port", M3_PORT(devices.stewartController.port), closed(1.0, 65535.0), P::Optional,
              true},
         }},
        {"devices.pose_tracker",
         {
             {"implementation",
              M3_IMPLEMENTATION(devices.poseTracker.implementation),
              {},
              P::Optional,
              false,
              kImplementations},
             {"latency_s", M3_NUMBER(devices.poseTracker.latencyS), closed(0.0, 10.0), P::Optional},
             {"watchdog_s", M3_NUMBER(devices.poseTracker.watchdogS), closed(1e-4, 10.0),
              P::Optional},
             {"address", M3_TEXT(devices.poseTracker.address), {}, P::Optional},
             {"port", M3_PORT(devices.poseTracker.port), closed(1.0, 65535.0), P::Optional, true},
         }},
        // Read by drivers/sim (SimSettingsLoader), never into Config.
        {"devices.faults", {}, true},
        {"plant", {}, true},
    };
}

#undef M3_NUMBER
#undef M3_VEC3
#undef M3_TEXT
#undef M3_MM_LIST
#undef M3_MM
#undef M3_PORT
#undef M3_IMPLEMENTATION

}  // namespace

const std::vector<SectionSpec>& configSchema() {
    static const std::vector<SectionSpec> schema = buildSchema();
    return schema;
}

}  // namespace m3::config_schema
