#pragma once
// Shared plumbing of m3ctl commands: the loaded configuration, JSON output, argument parsing.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config/Config.hpp"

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

/// Parses "a,b,c" into exactly `count` finite numbers; throws UsageError naming `argName`.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& argName);
/// Requires a finite number; throws UsageError naming `argName`.
double requireFinite(double value, const std::string& argName);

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

/// Print JSON on stdout (one document, two-space indent).
void printJson(const Json& json);

}  // namespace m3::cli

/// Registers a command at static-initialisation time: M3_COMMAND(addFoo) in the command's file.
#define M3_COMMAND(fn)                                                  \
    namespace {                                                         \
    const bool fn##Registered = (::m3::cli::registerCommand(fn), true); \
    }
