// m3ctl plant: the physics plant run open loop, to inspect its dynamics: the configuration's
// own plant section (errors, cable modes, towers, wind), as simulate runs it. The cabin starts at
// rest where the plant's own (perturbed) machine hangs it for the cable lengths the nominal
// model gives for the zenith pose (theta by the planner); the legs stay at home; the winches
// hold, or one steps at t = 1 s through its position reference (as the pulse card would
// command it, with the nominal drum radius). Writes a CSV time series: a header line, then
// numeric columns only, time first.
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>

#include "app/m3ctl/Command.hpp"
#include "core/config/NumberText.hpp"
#include "core/feed/CabinTarget.hpp"
#include "core/planner/ThetaPlanner.hpp"
#include "core/records/OutputFiles.hpp"
#include "core/stewart/StewartKinematics.hpp"
#include "core/trajectory/CabinStart.hpp"
#include "core/workspace/ReferencePaths.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"
#include "drivers/sim/plant/Plant.hpp"

namespace m3::cli {
namespace {

struct PlantArgs {
    double durationS = 0.0;
    double windMPerS = 0.0;
    double windAzimuthDeg = 0.0;
    std::uint64_t seed = 1;
    std::string stepCable;
    double rateHz = 100.0;
    std::string out;
};

void writeHeader(std::ostream& csv) {
    csv << "time_s,x_m,y_m,z_m,psi_rad,phi_rad,theta_rad";
    for (int i = 0; i < kCableCount; ++i) csv << ",tension_cabin_" << i << "_N";
    for (int i = 0; i < kCableCount; ++i) csv << ",unstretched_length_" << i << "_m";
    for (int i = 0; i < kLegCount; ++i) csv << ",leg_length_" << i << "_m";
    csv << '\n';
}

void writeRow(std::ostream& csv, const sim::PlantSnapshot& s) {
    csv << s.timeS;
    for (int k = 0; k < 6; ++k) csv << ',' << s.cabinPose[k];
    for (double t : s.tensionCabinN) csv << ',' << t;
    for (double l : s.unstretchedLengthM) csv << ',' << l;
    for (int i = 0; i < kLegCount; ++i) csv << ',' << s.legLengthM[i];
    csv << '\n';
}

/// Cable index 0..5 (whole, checked in the callback) and a step within +-1 m.
const std::vector<NumberRange> kStepRanges{closedRange(0.0, kCableCount - 1),
                                           closedRange(-1.0, 1.0)};

void addPlantCommand(CLI::App& app, Context& context) {
    auto args = std::make_shared<PlantArgs>();
    CLI::App* cmd = app.add_subcommand(
        "plant",
        "run the physics plant (the simulated machine, with its own errors) open loop from rest "
        "at the zenith pose and write its time series as CSV");
    cmd->add_option("--duration", args->durationS, "simulated time (s)")
        ->required()
        ->check(finiteIn(positiveUpTo(1e5)));
    CLI::Option* wind =
        cmd->add_option("--wind", args->windMPerS,
                        "mean wind speed (m/s; default: the configuration's plant.wind)")
            ->check(finiteIn(closedRange(0.0, 60.0)));
    CLI::Option* windAzimuth =
        cmd->add_option("--wind-azimuth", args->windAzimuthDeg,
                        "azimuth the wind blows towards (deg from global X; default: the "
                        "configuration's)")
            ->check(finiteIn(kAngleDeg));
    cmd->add_option("--seed", args->seed, "the machine's errors (0: exactly the nominal machine)")
        ->transform(seedNumber())
        ->capture_default_str();
    cmd->add_option("--step-cable", args->stepCable,
                    "I,DELTA_M: pay out cable I (0..5) by DELTA_M metres at t = 1 s "
                    "(negative: haul in)")
        ->check(numberList(kStepRanges, {"I", "DELTA_M"}));
    // The upper bound (the plant's own rate) is checked once the settings are known.
    cmd->add_option("--rate", args->rateHz, "samples per second in the CSV")
        ->check(finiteIn(openRange(0.0, std::numeric_limits<double>::infinity())))
        ->capture_default_str();
    cmd->add_option("--out", args->out, "CSV file to write")->required();
    cmd->callback([args, wind, windAzimuth, &context] {
        const double durationS = args->durationS;
        const double windMPerS = args->windMPerS;
        const double windAzimuthDeg = args->windAzimuthDeg;
        const double rateHz = args->rateHz;
        int stepCable = -1;
        double stepM = 0.0;
        if (!args->stepCable.empty()) {
            const std::vector<double> v =
                parseNumberList(args->stepCable, 2, "--step-cable", kStepRanges);
            if (v[0] != std::floor(v[0]))
                throw UsageError("--step-cable: the cable index must be a whole number 0..5");
            stepCable = static_cast<int>(v[0]);
            stepM = v[1];
            if (durationS <= 1.0)
                throw UsageError(
                    "--step-cable: the step comes at t = 1 s; --duration must exceed 1");
        }
        const Config& config = context.config();

        // Where the controller would put the cabin: the zenith pose, theta by the planner,
        // lengths by the nominal statics.
        const CabinStart start =
            planCabinStart(config, FeedTarget{zenithFocalPoint(config.reflector), Vec3::UnitZ()});
        if (!start.ok()) throw RefusedError(std::string("zenith pose: ") + start.reason);
        const Vec6& planned = start.cabinPose;
        const std::array<double, kCableCount>& lengths = start.lengthsM;

        // The configuration's own plant (its dynamics, errors and wind), as simulate runs it.
        sim::PlantSettings settings = sim::loadSimSettings(config.sourcePath).plant;
        if (wind->count() > 0) settings.wind.meanSpeedMPerS = windMPerS;
        if (windAzimuth->count() > 0) settings.wind.towardsAzimuthDeg = windAzimuthDeg;
        const std::string problem = settings.validate();
        if (!problem.empty()) throw UsageError(problem);
        const double stepS = settings.timing.stepS;
        requireInRange(rateHz, "--rate", positiveUpTo(1.0 / stepS),
                       "the plant steps every " + formatNumber(stepS) + " s");

        // A temporary beside --out, renamed over it at the end: a link planted at --out is
        // replaced, never written through, and a failed run leaves the old file as it was.
        std::unique_ptr<records::AtomicFile> file;
        try {
            file = std::make_unique<records::AtomicFile>(args->out);
        } catch (const std::system_error& e) {
            throw UsageError("--out: cannot write '" + args->out + "': " + e.code().message());
        }
        std::ostream& csv = file->stream();
        csv.precision(10);

        sim::Plant plant(sim::PlantParameters::draw(config, settings, args->seed));
        const StewartGeometry& geometry = plant.stewartGeometry();
        const Vec6 homeLegs = inverseKinematics(geometry, geometry.homePose);
        const sim::PlantSettleResult settled = plant.settle(lengths, homeLegs, planned);
        if (!settled.ok) throw RefusedError(std::string("plant settle: ") + settled.reason);

        const auto wallStart = std::chrono::steady_clock::now();
        writeHeader(csv);
        const auto samples = static_cast<long>(std::floor(durationS * rateHz + 1e-9));
        bool stepped = false;
        long rows = 0;
        for (long k = 0; k <= samples; ++k) {
            const double t = static_cast<double>(k) / rateHz;
            if (stepCable >= 0 && !stepped && t >= 1.0) {
                plant.advanceTo(1.0);
                const double motorRad =
                    stepM * config.winch.gearRatio / (0.5 * config.winch.payOutDiameterM());
                plant.setWinchReference(stepCable, motorRad, 0.0);
                stepped = true;
            }
            plant.advanceTo(t);
            writeRow(csv, plant.snapshot());
            ++rows;
        }
        try {
            file->commit();
        } catch (const std::system_error& e) {
            throw UsageError("--out: writing '" + args->out + "' failed: " + e.code().message());
        }
        const double wallS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

        const sim::PlantSnapshot last = plant.snapshot();
        Json json{{"out", args->out},
                  {"rows", rows},
                  {"columns", 7 + 2 * kCableCount + kLegCount},
                  {"duration_s", plant.timeS()},
                  {"seed", args->seed},
                  {"wind_m_per_s", settings.wind.meanSpeedMPerS},
                  {"plant_step_s", plant.stepS()},
                  {"substeps", plant.substeps()},
                  {"planned_pose_m_deg", poseToJsonDeg(planned)},
                  {"settled_pose_m_deg", poseToJsonDeg(settled.cabinPose)},
                  {"settled_offset_m", (settled.cabinPose.head<3>() - planned.head<3>()).norm()},
                  {"final_pose_m_deg", poseToJsonDeg(last.cabinPose)},
                  {"final_tensions_cabin_N", last.tensionCabinN},
                  {"wall_time_s", wallS},
                  {"real_time_factor", wallS > 0.0 ? plant.timeS() / wallS : 0.0}};
        if (stepCable >= 0)
            json["step_cable"] = {{"cable", stepCable}, {"delta_m", stepM}, {"at_s", 1.0}};
        printJson(json);
    });
}

}  // namespace
M3_COMMAND(addPlantCommand)
}  // namespace m3::cli
