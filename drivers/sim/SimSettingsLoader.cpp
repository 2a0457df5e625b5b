#include "drivers/sim/SimSettingsLoader.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "core/config/ConfigLoader.hpp"
#include "core/config/ConfigSchema.hpp"
#include "core/config/NumberText.hpp"
#include "core/config/StrictYaml.hpp"

namespace m3::sim {

namespace {

using config_schema::Bound;
using config_schema::Range;
using strict_yaml::allowed;
using strict_yaml::joined;
using strict_yaml::lineOf;
using strict_yaml::MapEntry;
using strict_yaml::Reader;
using strict_yaml::typeName;

constexpr Range closed(double lo, double hi) {
    return {lo, Bound::Inclusive, hi, Bound::Inclusive};
}
constexpr Range positiveUpTo(double hi) {
    return {0.0, Bound::Exclusive, hi, Bound::Inclusive};
}
constexpr Range fromUpToExcluding(double lo, double hi) {
    return {lo, Bound::Inclusive, hi, Bound::Exclusive};
}

/// One number of the plant section: "plant.<group>.<key>" (group "" for plant.<key>).
struct PlantField {
    const char* group;
    const char* key;
    double (*get)(const SimSettings&);
    void (*set)(SimSettings&, double);
    Range range;
    bool wholeNumber = false;
};

#define M3_FIELD(expr)                                     \
    [](const SimSettings& s) -> double { return s.expr; }, \
        [](SimSettings& s, double v) { s.expr = v; }

// Ranges are those of PlantSettings::validate() (the plant's own check, run again below) and,
// for the tracker, the simulator's limits.
const std::vector<PlantField>& plantFields() {
    static const std::vector<PlantField> fields{
        // Whole numbers up to 2^53 survive the double exactly.
        {"", "seed", [](const SimSettings& s) { return static_cast<double>(s.seed); },
         [](SimSettings& s, double v) { s.seed = static_cast<std::uint64_t>(v); },
         closed(0.0, 9007199254740992.0), true},
        {"errors", "cable_weight_sigma_fraction", M3_FIELD(plant.errors.cableWeightSigmaFraction),
         closed(0.0, 0.2)},
        {"errors", "cable_stiffness_sigma_fraction",
         M3_FIELD(plant.errors.cableStiffnessSigmaFraction), closed(0.0, 0.2)},
        {"errors", "tower_top_sigma_m", M3_FIELD(plant.errors.towerTopSigmaM), closed(0.0, 1.0)},
        {"errors", "drum_radius_sigma_fraction", M3_FIELD(plant.errors.drumRadiusSigmaFraction),
         closed(0.0, 0.05)},
        {"errors", "cabin_mass_sigma_fraction", M3_FIELD(plant.errors.cabinMassSigmaFraction),
         closed(0.0, 0.2)},
        {"errors", "cog_offset_sigma_m", M3_FIELD(plant.errors.cogOffsetSigmaM), closed(0.0, 0.2)},
        {"errors", "winch_zero_offset_sigma_m", M3_FIELD(plant.errors.winchZeroOffsetSigmaM),
         closed(0.0, 1.0)},
        {"errors", "leg_zero_offset_sigma_m", M3_FIELD(plant.errors.legZeroOffsetSigmaM),
         closed(0.0, 0.005)},
        {"errors", "stewart_joint_sigma_m", M3_FIELD(plant.errors.stewartJointSigmaM),
         closed(0.0, 0.005)},
        {"errors", "base_registration_sigma_m", M3_FIELD(plant.errors.baseRegistrationSigmaM),
         closed(0.0, 0.01)},
        {"errors", "base_registration_sigma_deg", M3_FIELD(plant.errors.baseRegistrationSigmaDeg),
         closed(0.0, 1.0)},
        {"errors", "target_registration_sigma_m", M3_FIELD(plant.errors.targetRegistrationSigmaM),
         closed(0.0, 0.01)},
        {"errors", "target_registration_sigma_deg",
         M3_FIELD(plant.errors.targetRegistrationSigmaDeg), closed(0.0, 1.0)},
        {"errors", "winding_radius_offset_m", M3_FIELD(plant.errors.windingRadiusOffsetM),
         closed(0.0, 0.1)},
        {"errors", "winding_radius_bias_sigma_fraction",
         M3_FIELD(plant.errors.windingRadiusBiasSigmaFraction), closed(0.0, 0.05)},
        {"errors", "rope_modulus_bias_sigma_fraction",
         M3_FIELD(plant.errors.ropeModulusBiasSigmaFraction), closed(0.0, 0.3)},
        {"errors", "bedding_in_strain_mean", M3_FIELD(plant.errors.beddingInStrainMean),
         closed(0.0, 0.01)},
        {"errors", "bedding_in_strain_sigma", M3_FIELD(plant.errors.beddingInStrainSigma),
         closed(0.0, 0.005)},
        {"errors", "feed_target_registration_sigma_m",
         M3_FIELD(plant.errors.feedTargetRegistrationSigmaM), closed(0.0, 0.01)},
        {"errors", "feed_target_registration_sigma_deg",
         M3_FIELD(plant.errors.feedTargetRegistrationSigmaDeg), closed(0.0, 1.0)},
        {"wind", "mean_speed_m_per_s", M3_FIELD(plant.wind.meanSpeedMPerS), closed(0.0, 60.0)},
        {"wind", "towards_azimuth_deg", M3_FIELD(plant.wind.towardsAzimuthDeg),
         closed(-360.0, 360.0)},
        {"wind", "turbulence_intensity", M3_FIELD(plant.wind.turbulenceIntensity),
         closed(0.0, 1.0)},
        {"wind", "integral_length_scale_m", M3_FIELD(plant.wind.integralLengthScaleM),
         closed(1.0, 1000.0)},
        {"wind", "air_density_kg_per_m3", M3_FIELD(plant.wind.airDensityKgPerM3), closed(0.5, 1.5)},
        {"wind", "drag_coefficient", M3_FIELD(plant.wind.dragCoefficient), closed(0.0, 3.0)},
        {"wind", "drag_area_m2", M3_FIELD(plant.wind.dragAreaM2), closed(0.0, 1000.0)},
        {"wind", "centre_of_pressure_height_m", M3_FIELD(plant.wind.centreOfPressureHeightM),
         closed(-20.0, 20.0)},
        {"wind", "gust_spectrum",
         [](const SimSettings& s) { return static_cast<double>(s.plant.wind.gustSpectrum); },
         [](SimSettings& s, double v) { s.plant.wind.gustSpectrum = static_cast<int>(v); },
         closed(0.0, 1.0), true},
        {"cables", "modes",
         [](const SimSettings& s) { return static_cast<double>(s.plant.cables.modes); },
         [](SimSettings& s, double v) { s.plant.cables.modes = static_cast<int>(v); },
         closed(0.0, 2.0), true},
        {"cables", "structural_damping_ratio", M3_FIELD(plant.cables.structuralDampingRatio),
         closed(0.0, 0.2)},
        {"cables", "drag_coefficient", M3_FIELD(plant.cables.dragCoefficient), closed(0.0, 3.0)},
        {"towers", "modal_mass_kg", M3_FIELD(plant.towers.modalMassKg), closed(1.0, 1e8)},
        {"towers", "natural_frequency_hz", M3_FIELD(plant.towers.naturalFrequencyHz),
         closed(0.0, 50.0)},
        {"towers", "damping_ratio", M3_FIELD(plant.towers.dampingRatio), closed(0.0, 0.5)},
        {"damping", "cable_chord_Ns_per_m", M3_FIELD(plant.damping.cableChordNsPerM),
         closed(0.0, 1e5)},
        {"damping", "angular_Nms_per_rad", M3_FIELD(plant.damping.angularNmsPerRad),
         closed(0.0, 1e5)},
        {"winch_servo", "natural_frequency_hz", M3_FIELD(plant.winchServo.naturalFrequencyHz),
         closed(0.1, 100.0)},
        {"winch_servo", "damping_ratio", M3_FIELD(plant.winchServo.dampingRatio),
         closed(0.05, 5.0)},
        {"winch_servo", "peak_torque_factor", M3_FIELD(plant.winchServo.peakTorqueFactor),
         closed(1.0, 10.0)},
        {"winch_servo", "inertia_at_motor_kg_m2", M3_FIELD(plant.winchServo.inertiaAtMotorKgM2),
         closed(1e-5, 10.0)},
        {"leg_servo", "natural_frequency_hz", M3_FIELD(plant.legServo.naturalFrequencyHz),
         closed(0.1, 200.0)},
        {"leg_servo", "damping_ratio", M3_FIELD(plant.legServo.dampingRatio), closed(0.05, 5.0)},
        {"timing", "step_s", M3_FIELD(plant.timing.stepS), closed(1e-5, 1e-2)},
        {"timing", "substeps",
         [](const SimSettings& s) { return static_cast<double>(s.plant.timing.substeps); },
         [](SimSettings& s, double v) { s.plant.timing.substeps = static_cast<int>(v); },
         closed(1.0, 64.0), true},
        {"timing", "reference_extrapolation_s", M3_FIELD(plant.timing.referenceExtrapolationS),
         closed(0.0, 10.0)},
        {"tracker", "position_noise_m", M3_FIELD(tracker.positionNoiseM), closed(0.0, 1.0)},
        {"tracker", "orientation_noise_arcsec", M3_FIELD(tracker.orientationNoiseArcsec),
         closed(0.0, 3600.0)},
        {"tracker", "latency_s", M3_FIELD(tracker.latencyS), closed(0.0, kMaxTrackerLatencyS)},
        {"tracker", "dropout_probability", M3_FIELD(tracker.dropoutProbability),
         fromUpToExcluding(0.0, 1.0)},
        {"tracker", "beam_break_rate_per_s", M3_FIELD(tracker.beamBreakRatePerS),
         closed(0.0, 100.0)},
        {"tracker", "beam_break_duration_s", M3_FIELD(tracker.beamBreakDurationS),
         positiveUpTo(3600.0)},
        {"tracker", "reacquire_s", M3_FIELD(tracker.reacquireS), closed(0.0, 3600.0)},
        {"tracker", "systematic_mpe_constant_m", M3_FIELD(tracker.systematicMpeConstantM),
         closed(0.0, 0.01)},
        {"tracker", "systematic_mpe_per_m", M3_FIELD(tracker.systematicMpePerM), closed(0.0, 1e-3)},
        {"tracker", "systematic_time_constant_s", M3_FIELD(tracker.systematicTimeConstantS),
         positiveUpTo(86400.0)},
        {"tracker", "orientation_systematic_arcsec", M3_FIELD(tracker.orientationSystematicArcsec),
         closed(0.0, 3600.0)},
        {"tracker", "latency_jitter_s", M3_FIELD(tracker.latencyJitterS), closed(0.0, 0.05)},
        {"tracker", "clock_rate_sigma_ppm", M3_FIELD(tracker.clockRateSigmaPpm),
         closed(0.0, 1000.0)},
        {"tracker", "clock_offset_s", M3_FIELD(tracker.clockOffsetS), closed(-1.0, 1.0)},
        {"tracker", "timestamp_jitter_s", M3_FIELD(tracker.timestampJitterS), closed(0.0, 0.01)},
        {"tracker", "station_x_m", M3_FIELD(tracker.stationM[0]), closed(-1000.0, 1000.0)},
        {"tracker", "station_y_m", M3_FIELD(tracker.stationM[1]), closed(-1000.0, 1000.0)},
        {"tracker", "station_z_m", M3_FIELD(tracker.stationM[2]), closed(-1000.0, 1000.0)},
        {"tracker", "beam_clearance_m", M3_FIELD(tracker.beamClearanceM), closed(0.0, 1.0)},
    };
    return fields;
}

#undef M3_FIELD

std::string numberAllowed(const Range& range, bool wholeNumber) {
    return (wholeNumber ? "a whole number " : "") + range.describe();
}

// ---------------------------------------------------------------- faults

/// Keys of a fault entry; which parameters each mode takes.
const std::vector<std::string> kFaultKeys{"device",     "mode",          "channel", "start_s",
                                          "duration_s", "garbage",       "bias",    "drift_per_s",
                                          "delay_s",    "drop_fraction", "force_N"};

std::vector<std::string> parametersOf(FaultMode mode) {
    switch (mode) {
        case FaultMode::Garbage:
            return {"garbage"};
        case FaultMode::Wrong:
            return {"bias", "drift_per_s"};
        case FaultMode::Delayed:
            return {"delay_s"};
        case FaultMode::Intermittent:
            return {"drop_fraction"};
        case FaultMode::LegOverload:
            return {"force_N"};
        default:
            return {};
    }
}

std::vector<std::string> modesOf(FaultDevice device) {
    std::vector<std::string> modes{"off", "stuck", "garbage", "wrong", "delayed", "intermittent"};
    if (device == FaultDevice::CableDrives) modes.emplace_back("winch_fault");
    if (device == FaultDevice::StewartController) modes.emplace_back("leg_overload");
    if (device == FaultDevice::PoseTracker) modes.emplace_back("beam_break");
    return modes;
}

class SimParser {
  public:
    explicit SimParser(std::string source) : reader_(std::move(source)) {}

    SimSettings parse(const YAML::Node& root) {
        if (!root.IsMap()) {
            reader_.fail(
                lineOf(root, 0), "",
                std::string("the top level is ") + typeName(root) + allowed("a map of sections"));
        }
        SimSettings settings;
        if (const MapEntry* plant = child(root, "", "plant")) readPlant(*plant, settings);
        if (const MapEntry* devices = child(root, "", "devices")) {
            if (devices->value.IsMap()) {
                if (const MapEntry* faults = child(devices->value, "devices", "faults")) {
                    readFaults(*faults, settings);
                }
            }
            // A devices: that is not a map is the core loader's to refuse.
        }
        return settings;
    }

  private:
    /// The entry `key` of `map` (nullptr if absent), refusing it twice.
    const MapEntry* child(const YAML::Node& map, const std::string& path, const std::string& key) {
        const MapEntry* found = nullptr;
        for (auto it = map.begin(); it != map.end(); ++it) {
            const YAML::Node keyNode = it->first;
            if (!keyNode.IsScalar() || keyNode.Scalar() != key) continue;
            const int line = lineOf(keyNode, lineOf(map, 0));
            if (found != nullptr) {
                reader_.fail(line, Reader::join(path, key),
                             "duplicate key (first given on line " +
                                 std::to_string(found->keyLine) + ")" + allowed("each key once"));
            }
            kept_.push_back({key, line, it->second});
            found = &kept_.back();
        }
        return found;
    }

    void readPlant(const MapEntry& plant, SimSettings& settings) {
        std::vector<std::string> groups;
        std::vector<std::string> topKeys;
        for (const PlantField& f : plantFields()) {
            const std::string group = f.group;
            if (group.empty()) {
                topKeys.emplace_back(f.key);
            } else if (std::find(groups.begin(), groups.end(), group) == groups.end()) {
                groups.push_back(group);
            }
        }
        std::vector<std::string> keys = topKeys;
        keys.insert(keys.end(), groups.begin(), groups.end());
        const std::vector<MapEntry> entries = mapEntries(plant, "plant", keys);
        for (const PlantField& f : plantFields()) {
            if (f.group[0] != '\0') continue;
            if (const MapEntry* e = Reader::find(entries, f.key))
                readField(*e, "plant", f, settings);
        }
        for (const std::string& group : groups) {
            const MapEntry* groupEntry = Reader::find(entries, group);
            if (groupEntry == nullptr) continue;
            const std::string path = "plant." + group;
            std::vector<std::string> groupKeys;
            for (const PlantField& f : plantFields()) {
                if (group == f.group) groupKeys.emplace_back(f.key);
            }
            const std::vector<MapEntry> groupEntries = mapEntries(*groupEntry, path, groupKeys);
            for (const PlantField& f : plantFields()) {
                if (group != f.group) continue;
                const MapEntry* e = Reader::find(groupEntries, f.key);
                if (e != nullptr) {
                    readField(*e, path, f, settings);
                    lines_[path + "." + f.key] = e->keyLine;
                } else {
                    lines_[path + "." + f.key] = groupEntry->keyLine;
                }
            }
        }
        crossCheckPlant(settings, plant.keyLine);
    }

    std::vector<MapEntry> mapEntries(const MapEntry& entry, const std::string& path,
                                     const std::vector<std::string>& keys) const {
        if (!entry.value.IsMap()) {
            reader_.fail(entry.keyLine, path,
                         std::string("expected a map of fields, got ") + typeName(entry.value) +
                             allowed("a map of " + joined(keys)));
        }
        return reader_.entries(entry.value, path, keys);
    }

    void readField(const MapEntry& e, const std::string& path, const PlantField& f,
                   SimSettings& settings) const {
        const std::string field = path + "." + f.key;
        f.set(settings, reader_.number(e.value, e.keyLine, field, f.range, f.wholeNumber,
                                       numberAllowed(f.range, f.wholeNumber)));
    }

    int lineOfField(const std::string& path, int fallback) const {
        const auto it = lines_.find(path);
        return it == lines_.end() ? fallback : it->second;
    }

    void crossCheckPlant(const SimSettings& settings, int plantLine) const {
        // PlantSettings::validate(): the leg servo's saturated phases are integrated only
        // approximately, so omega_n * step must stay small.
        const double omegaStep =
            settings.plant.timing.stepS * 2.0 * kPi * settings.plant.legServo.naturalFrequencyHz;
        if (omegaStep > 0.5) {
            const std::string path = "plant.timing.step_s";
            const double limit = 0.5 / (2.0 * kPi * settings.plant.legServo.naturalFrequencyHz);
            reader_.fail(
                lineOfField(path, plantLine), path,
                formatNumber(settings.plant.timing.stepS) +
                    " x 2 pi x leg_servo.natural_frequency_hz = " + formatNumber(omegaStep) +
                    " exceeds 0.5" + allowed("≤ " + formatNumber(limit)));
        }
        // Whatever else the plant's own check knows.
        const std::string problem = settings.plant.validate();
        if (!problem.empty()) reader_.fail(plantLine, "plant", problem);
    }

    void readFaults(const MapEntry& faults, SimSettings& settings) const {
        const std::string path = "devices.faults";
        if (faults.value.IsNull()) return;  // "faults:" with nothing: none
        if (!faults.value.IsSequence()) {
            reader_.fail(faults.keyLine, path,
                         std::string("expected a list of faults, got ") + typeName(faults.value) +
                             allowed("a list of maps of " + joined(kFaultKeys)));
        }
        for (std::size_t i = 0; i < faults.value.size(); ++i) {
            const YAML::Node node = faults.value[i];
            const std::string elementPath = path + "[" + std::to_string(i) + "]";
            const int line = lineOf(node, faults.keyLine);
            if (!node.IsMap()) {
                reader_.fail(line, elementPath,
                             std::string("expected a map, got ") + typeName(node) +
                                 allowed("a map of " + joined(kFaultKeys)));
            }
            settings.faults.push_back(readFault(node, line, elementPath));
        }
    }

    FaultSpec readFault(const YAML::Node& node, int line, const std::string& path) const {
        const std::vector<MapEntry> entries = reader_.entries(node, path, kFaultKeys);
        FaultSpec spec;
        const auto required = [&](const char* key) -> const MapEntry& {
            const MapEntry* e = Reader::find(entries, key);
            if (e == nullptr) {
                reader_.fail(line, path + "." + key,
                             std::string("required field is missing") +
                                 allowed(std::string(key) == "device"
                                             ? "one of cable_drives, stewart_controller, "
                                               "pose_tracker"
                                             : "a fault mode"));
            }
            return *e;
        };
        const MapEntry& deviceEntry = required("device");
        const std::string deviceName =
            reader_.choice(deviceEntry.value, deviceEntry.keyLine, path + ".device",
                           {"cable_drives", "stewart_controller", "pose_tracker"});
        parseFaultDevice(deviceName, spec.device);
        const MapEntry& modeEntry = required("mode");
        const std::vector<std::string> modes = modesOf(spec.device);
        const std::string modeName =
            reader_.choice(modeEntry.value, modeEntry.keyLine, path + ".mode",
                           {"off", "stuck", "garbage", "wrong", "delayed", "intermittent",
                            "winch_fault", "leg_overload", "beam_break"});
        parseFaultMode(modeName, spec.mode);
        if (std::find(modes.begin(), modes.end(), modeName) == modes.end()) {
            reader_.fail(
                modeEntry.keyLine, path + ".mode",
                "'" + modeName + "' is not a mode of " + deviceName + allowed(joined(modes)));
        }
        const std::vector<std::string> parameters = parametersOf(spec.mode);
        for (const MapEntry& e : entries) {
            const bool common = e.key == "device" || e.key == "mode" || e.key == "channel" ||
                                e.key == "start_s" || e.key == "duration_s";
            if (common ||
                std::find(parameters.begin(), parameters.end(), e.key) != parameters.end())
                continue;
            reader_.fail(
                e.keyLine, path + "." + e.key,
                "does not apply to mode " + modeName +
                    allowed(parameters.empty() ? "no parameters for " + modeName
                                               : "for " + modeName + ": " + joined(parameters)));
        }
        const auto number = [&](const char* key, const Range& range, bool whole, double& out) {
            if (const MapEntry* e = Reader::find(entries, key)) {
                out = reader_.number(e->value, e->keyLine, path + "." + key, range, whole,
                                     numberAllowed(range, whole));
                return e;
            }
            return static_cast<const MapEntry*>(nullptr);
        };
        double channel = kAllChannels;
        if (const MapEntry* e = number("channel", closed(0.0, kCableCount - 1.0), true, channel)) {
            FaultSpec probe = spec;
            probe.channel = static_cast<int>(channel);
            const devices::Result valid = validate(probe);
            if (!valid.ok()) {
                reader_.fail(e->keyLine, path + ".channel",
                             std::string(valid.reason.view()) +
                                 allowed("no channel for " + modeName + " on " + deviceName));
            }
        }
        spec.channel = static_cast<int>(channel);
        number("start_s", closed(0.0, 1e9), false, spec.startS);
        number("duration_s", positiveUpTo(1e9), false, spec.durationS);
        number("bias", closed(-1e12, 1e12), false, spec.bias);
        number("drift_per_s", closed(-1e12, 1e12), false, spec.driftPerS);
        number("force_N", closed(0.0, 1e8), false, spec.forceN);
        const auto parameterRequired = [&](const char* key, const Range& range, double& out) {
            if (number(key, range, false, out) == nullptr) {
                reader_.fail(line, path + "." + key,
                             "required for mode " + modeName + allowed(range.describe()));
            }
        };
        if (spec.mode == FaultMode::Delayed) {
            parameterRequired("delay_s", positiveUpTo(kMaxFaultDelayS), spec.delayS);
        }
        if (spec.mode == FaultMode::Intermittent) {
            parameterRequired("drop_fraction", positiveUpTo(1.0), spec.dropFraction);
        }
        if (const MapEntry* e = Reader::find(entries, "garbage")) {
            const std::string kind =
                reader_.choice(e->value, e->keyLine, path + ".garbage", {"nan", "out_of_range"});
            parseGarbageKind(kind, spec.garbage);
        }
        const devices::Result valid = validate(spec);  // everything above should have caught it
        if (!valid.ok()) reader_.fail(line, path, std::string(valid.reason.view()));
        return spec;
    }

    Reader reader_;
    std::deque<MapEntry> kept_;  ///< entries handed out by child(); a deque keeps them in place
    std::map<std::string, int> lines_;  ///< plant field path -> line of its key
};

}  // namespace

SimSettings loadSimSettingsFromString(const std::string& yamlText, const std::string& sourceName) {
    const YAML::Node document = strict_yaml::loadSingleDocument(yamlText, sourceName);
    return SimParser(sourceName).parse(document);
}

SimSettings loadSimSettings(const std::string& path) {
    return loadSimSettingsFromString(strict_yaml::readConfigFile(path), path);
}

}  // namespace m3::sim
