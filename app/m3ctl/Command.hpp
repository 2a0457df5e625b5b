#pragma once
// Shared plumbing of m3ctl commands: the loaded configuration, JSON output, argument parsing.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/config/ConfigSchema.hpp"

namespace m3::cli {

/// A refusal the user can act on: printed on stderr, exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A well-formed request the models refuse (infeasible pose, outside limits): the JSON result
/// has been printed with its reason; this adds the message on stderr and exit code 4.
struct RefusedError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A run stopped by a signal (SIGINT, SIGTERM) after it closed its record and wrote its
/// outputs: the message on stderr, exit code 128 + the signal's number (as a shell reports a
/// process the signal ended).
struct StoppedError : std::runtime_error {
    StoppedError(int number, const std::string& what) : std::runtime_error(what), signal(number) {}
    int signal;
};

struct Context {
    std::string configPath;
    /// Loads (once) and returns the configuration named by --config.
    std::function<const Config&()> config;
};

using Json = nlohmann::json;

// ------------------------------------------------------------------ numbers on the command line
//
// Every number an option takes goes through one check: plain decimal text as the configuration
// loader reads it (core/config/NumberText: no hex, no "1_000", no trailing text), finite, and
// inside the option's range. CLI11's own Range lets NaN through (every comparison with NaN is
// false) and its conversions take hex, octal and wrapped negative integers; none of them is
// used for numbers.

/// The allowed values of a number, worded like the configuration's ("≥ 0.001 and ≤ 1").
using NumberRange = config_schema::Range;
/// lo ≤ x ≤ hi.
constexpr NumberRange closedRange(double lo, double hi) {
    return {lo, config_schema::Bound::Inclusive, hi, config_schema::Bound::Inclusive};
}
/// lo < x < hi.
constexpr NumberRange openRange(double lo, double hi) {
    return {lo, config_schema::Bound::Exclusive, hi, config_schema::Bound::Exclusive};
}
/// 0 < x ≤ hi.
constexpr NumberRange positiveUpTo(double hi) {
    return {0.0, config_schema::Bound::Exclusive, hi, config_schema::Bound::Inclusive};
}
/// Any finite number.
constexpr NumberRange anyFinite() {
    return closedRange(-std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity());
}
/// Positions on the command line (m): anything on a site of a few kilometres.
constexpr NumberRange kPositionM = closedRange(-1e4, 1e4);
/// Angles on the command line (deg): one turn either way.
constexpr NumberRange kAngleDeg = closedRange(-360.0, 360.0);

/// The one check: "" when `text` is a finite number inside `range` (stored in `value`), else
/// the problem, e.g. "nan is not a finite number (allowed: ≥ 0.001 and ≤ 1)".
std::string numberProblem(const std::string& text, const NumberRange& range, double& value);

/// CLI11 validator of a number option by numberProblem; the error reads
/// "--spacing: nan is not a finite number (allowed: ≥ 0.001 and ≤ 1)", exit code 2.
CLI::Validator finiteIn(const NumberRange& range);

/// CLI11 validator of a list "a,b,c" of exactly ranges.size() numbers, the k-th in ranges[k]
/// (names[k] says what it is, for the message). No empty items (a trailing comma), no hex;
/// blanks around an item are allowed.
CLI::Validator numberList(const std::vector<NumberRange>& ranges,
                          const std::vector<std::string>& names);
/// Ranges and names of a pose x,y,z,a,b,c (m, deg) and of a cabin target X,Y,Z,psi,phi.
std::vector<NumberRange> poseRanges();
std::vector<std::string> poseNames();

/// CLI11 validator of a seed: a whole number 0 ... 2^64 - 1 in decimal digits (no sign, no
/// fraction, no exponent; never wrapped or saturated). Leading zeros are read as decimal: give
/// it with ->transform(seedNumber()), which lets it rewrite "010" to "10" (CLI11 itself would
/// read octal).
CLI::Validator seedNumber();
/// A count given as a number whose range finiteIn has checked: refused unless whole.
int wholeNumber(double value, const char* name);

/// Parses "a,b,c" into exactly `count` finite numbers (each in `ranges[k]` when given); throws
/// UsageError naming `argName`. The numberList validator runs the same code at parse time.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& argName,
                                    const std::vector<NumberRange>& ranges = {});
/// Requires a finite number; throws UsageError naming `argName`.
double requireFinite(double value, const std::string& argName);
/// Requires a finite number inside `range` (a range known only once the configuration is
/// loaded); throws UsageError naming the option, the value and the range, with `why` after
/// the range ("the planner's theta bracket").
double requireInRange(double value, const std::string& argName, const NumberRange& range,
                      const std::string& why = "");

Json toJson(const Vec3& v);
Json toJson(const Vec6& v);
/// Pose (m, rad) as [x, y, z, a, b, c] in metres and degrees.
Json poseToJsonDeg(const Vec6& pose);
/// Pose from [x, y, z, a, b, c] in metres and degrees.
Vec6 poseFromDeg(const std::vector<double>& values);

/// Each command file defines one of these; main.cpp calls them all.
using CommandRegistrar = void (*)(CLI::App& app, Context& context);
void registerCommand(CommandRegistrar registrar);
const std::vector<CommandRegistrar>& registeredCommands();

/// JSON pointer ("/cables/0/H_N") of the first number in `json` that is not finite (JSON has
/// none: nlohmann would write null), nullopt when all are finite.
std::optional<std::string> firstNonFinite(const Json& json);
/// Throws RefusedError naming the first non-finite number of a result (a computation that
/// overflowed), so that it is refused with exit code 4 instead of written as null.
void requireFiniteResult(const Json& json);
/// Print JSON on stdout (one document, two-space indent); refuses a non-finite result
/// (requireFiniteResult) and then prints nothing.
void printJson(const Json& json);

/// The whole tool: parses argv, runs the command, prints errors; returns the exit code
/// (0 done, 1 internal error, 2 bad argument, 3 configuration refused, 4 request refused).
/// `beforeParse` (tests) sees the assembled command line before it parses argv.
int run(int argc, const char* const* argv, const std::function<void(CLI::App&)>& beforeParse = {});

}  // namespace m3::cli

/// Registers a command at static-initialisation time: M3_COMMAND(addFoo) in the command's file.
#define M3_COMMAND(fn)                                                  \
    namespace {                                                         \
    const bool fn##Registered = (::m3::cli::registerCommand(fn), true); \
    }
