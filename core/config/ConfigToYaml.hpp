#pragma once
// The configuration as YAML text, for the run record's snapshot of the machine model.
#include <string>

#include "core/config/Config.hpp"

namespace m3 {

/// Every field the loader reads (derived leg limits included, tower tops not: they are
/// recomputed), numbers in shortest round-trip form, so that
/// loadConfigFromString(configToYaml(c), name) reproduces c exactly (sourcePath aside).
std::string configToYaml(const Config& config);

}  // namespace m3
