#include "scenes/device_preset.h"

#include <algorithm>
#include <filesystem>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "scenes/yaml_reader.h"

namespace etasim {
std::vector<std::string> DevicePresetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(AssetPath("devices"), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

DevicePreset LoadDevicePreset(const std::string& name_or_path, const std::string& referring_file,
                              int line) {
  const auto names = DevicePresetNames();
  std::string path;
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    path = AssetPath("devices/" + name_or_path + ".yaml");
  } else {
    const std::string ext = std::filesystem::path(name_or_path).extension().string();
    if (name_or_path.find('/') == std::string::npos && ext != ".yaml" && ext != ".yml")
      ThrowInputError(referring_file, line, "device",
                      "'" + name_or_path + "' is not a device preset (allowed: " +
                          JoinNames(names) + ", or a .yaml file)");
    path = ResolveUserPath(name_or_path, referring_file);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      ThrowInputError(referring_file, line, "device", "no such device file '" + name_or_path + "'");
  }
  YamlMap root = YamlMap::LoadFile(path);
  DevicePreset p;
  p.file = path;
  p.name = root.String("name", std::filesystem::path(path).stem().string());
  p.source = root.RequiredString("source");
  p.device = ReadDeviceSpec(root.Map("device"));
  root.Finish();
  return p;
}

void ApplyDevicePreset(Scenario& scenario, const DevicePreset& preset) {
  scenario.device = preset.device;
}

}  // namespace etasim
