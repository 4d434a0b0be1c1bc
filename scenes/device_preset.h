#pragma once
// Named devices: a seed's whole device (sensor, mount, detector with its options, encoding) in
// one file, assets/devices/NAME.yaml, so `trial --device seed003_belt` runs that seed's system
// on any scenario. The file holds the `device:` mapping of a scenario plus its source.

#include <string>
#include <vector>

#include "scenes/scenario.h"

namespace etasim {

struct DevicePreset {
  std::string name;
  std::string source;  ///< the paper and section the device is taken from
  std::string file;
  DeviceSpec device;
};

/// Names of the presets shipped in assets/devices (sorted).
std::vector<std::string> DevicePresetNames();
/// A built-in preset by name, or a preset file (a path, or a name ending in .yaml); unknown
/// names are an InputError at (referring_file, line, key) listing the built-ins.
DevicePreset LoadDevicePreset(const std::string& name_or_path,
                              const std::string& referring_file = "--device", int line = 0);
/// `scenario` with its device replaced by the preset's.
void ApplyDevicePreset(Scenario& scenario, const DevicePreset& preset);

}  // namespace etasim
