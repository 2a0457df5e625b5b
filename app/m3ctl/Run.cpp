// m3ctl's command line: the options shared by every command, the commands, the exit codes.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "app/m3ctl/Command.hpp"
#include "core/config/ConfigLoader.hpp"

namespace m3::cli {

namespace {

// A relative path that does not exist from the working directory is looked up in the source
// tree the tool was built from, so `build/app/m3ctl` works from anywhere in a checkout.
std::string resolveConfigPath(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::exists(path, error) || fs::path(path).is_absolute()) return path;
    const fs::path inSource = fs::path(M3_SOURCE_DIR) / path;
    return fs::exists(inSource, error) ? inSource.string() : path;
}

std::string commandList(CLI::App& app) {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({}))
        names += (names.empty() ? "" : ", ") + sub->get_name();
    return names;
}

}  // namespace

int run(int argc, const char* const* argv, const std::function<void(CLI::App&)>& beforeParse) {
    CLI::App app{
        "m3ctl — models, planner and simulations of the M3 feed support.\n"
        "Lengths in metres, angles in degrees, forces in newtons; poses x,y,z,a,b,c with X-Y-Z "
        "Euler angles. Output is JSON on stdout; errors go to stderr with a non-zero exit."};
    app.require_subcommand(1);
    app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
        return "m3ctl: " + CLI::FailureMessage::simple(failed, e);
    });
    Context context;
    context.configPath = M3_DEFAULT_CONFIG;
    app.add_option("--config", context.configPath, "machine configuration (YAML)")
        ->capture_default_str();
    // Nothing is half-applied: the configuration is held only once it loaded whole.
    std::optional<Config> loaded;
    context.config = [&]() -> const Config& {
        if (!loaded) loaded = loadConfig(resolveConfigPath(context.configPath));
        return *loaded;
    };
    for (auto registrar : registeredCommands()) registrar(app, context);
    if (beforeParse) beforeParse(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // No command, or a word where the command belongs that names none: say so, with the
        // commands. (Other errors, such as --config without its value, keep CLI11's message.)
        const bool noCommand = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr &&
                               app.get_subcommands().empty() &&
                               std::string(e.what()).find("subcommand") != std::string::npos;
        if (noCommand) {
            const std::vector<std::string> rest = app.remaining();
            if (rest.empty() || rest.front().empty() || rest.front().front() != '-') {
                std::cerr << "m3ctl: "
                          << (rest.empty() ? std::string("no command given")
                                           : "unknown command '" + rest.front() + "'")
                          << "\ncommands: " << commandList(app)
                          << "\nRun with --help for more information.\n";
                return 2;
            }
        }
        // CLI11 prints the message (and --help its text); a bad argument exits with 2 as
        // documented, not with CLI11's own codes.
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const ConfigError& e) {
        std::cerr << "m3ctl: configuration refused: " << e.what() << '\n';
        return 3;
    } catch (const StoppedError& e) {
        std::cerr << "m3ctl: " << e.what() << '\n';
        return 128 + e.signal;
    } catch (const RefusedError& e) {
        std::cerr << "m3ctl: refused: " << e.what() << '\n';
        return 4;
    } catch (const UsageError& e) {
        std::cerr << "m3ctl: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "m3ctl: error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}

}  // namespace m3::cli
