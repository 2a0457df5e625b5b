#pragma once
// Reads the simulated world's sections — plant: and devices.faults — from a configuration
// file, as strictly as the core's loader reads the rest and with the same errors
// (m3::ConfigError, "file:line: field: problem (allowed: ...)"). Every field may be left out
// (defaults of PlantSettings and SimSettings); unknown keys, wrong types, values out of range
// and faults that do not fit their device are refused. The other sections are the core's
// loader's business and are not looked at here.
#include <string>

#include "drivers/sim/SimSettings.hpp"

namespace m3::sim {

SimSettings loadSimSettings(const std::string& path);
SimSettings loadSimSettingsFromString(const std::string& yamlText, const std::string& sourceName);

}  // namespace m3::sim
