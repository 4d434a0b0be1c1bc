#pragma once
// Reads scenario YAML (docs/ARCHITECTURE.md §3) strictly: unknown keys, wrong types and
// out-of-range values are InputErrors with file:line, the key path and what is allowed.

#include <string>

#include "scenes/scenario.h"

namespace etasim {

/// Loads a scenario file. Relative asset paths resolve as in ResolveUserPath.
Scenario LoadScenario(const std::string& path);
/// Parses scenario text; `name` is used as the file name in messages and path resolution.
Scenario ParseScenario(const std::string& text, const std::string& name);
/// The built-in default scenario (assets/scenarios/default.yaml, compiled into the binary).
Scenario DefaultScenario();
/// Its YAML text.
const std::string& DefaultScenarioText();
/// Reads a `device:` mapping (of a scenario or a device preset, scenes/device_preset.h).
class YamlMap;
DeviceSpec ReadDeviceSpec(YamlMap m);

}  // namespace etasim
