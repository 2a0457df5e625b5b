// m3ctl — scriptable access to the M3 feed-support models: JSON on stdout, errors on stderr.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/m3ctl/Command.hpp"
#include "core/config/ConfigLoader.hpp"

namespace {

// A relative path that does not exist from the working directory is looked up in the source
// tree the tool was built from, so `build/app/m3ctl` works from anywhere in a checkout.
std::string resolveConfigPath(const std::string& path) {
    namespace fs = std::filesystem;
    if (fs::exists(path) || fs::path(path).is_absolute()) return path;
    const fs::path inSource = fs::path(M3_SOURCE_DIR) / path;
    return fs::exists(inSource) ? inSource.string() : path;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "m3ctl — models, planner and simulations of the M3 feed support.\n"
        "Lengths in metres, angles in degrees, forces in newtons; poses x,y,z,a,b,c with X-Y-Z "
        "Euler angles. Output is JSON on stdout; errors go to stderr with a non-zero exit."};
    app.require_subcommand(1);
    m3::cli::Context context;
    context.configPath = M3_DEFAULT_CONFIG;
    app.add_option("--config", context.configPath, "machine configuration (YAML)")
        ->capture_default_str();
    std::optional<m3::Config> loaded;
    context.config = [&]() -> const m3::Config& {
        if (!loaded) loaded = m3::loadConfig(resolveConfigPath(context.configPath));
        return *loaded;
    };
    for (auto registrar : m3::cli::registeredCommands()) registrar(app, context);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 prints the message (and --help its text); a bad argument exits with 2 as
        // documented, not with CLI11's own codes.
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const m3::ConfigError& e) {
        std::cerr << "m3ctl: configuration refused: " << e.what() << '\n';
        return 3;
    } catch (const m3::cli::StoppedError& e) {
        std::cerr << "m3ctl: " << e.what() << '\n';
        return 128 + e.signal;
    } catch (const m3::cli::RefusedError& e) {
        std::cerr << "m3ctl: refused: " << e.what() << '\n';
        return 4;
    } catch (const m3::cli::UsageError& e) {
        std::cerr << "m3ctl: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "m3ctl: error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
