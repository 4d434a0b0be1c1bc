#include "trials/walker_profile.h"

#include <algorithm>
#include <filesystem>

#include "scenes/asset_paths.h"
#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"

namespace etasim {

std::vector<std::string> WalkerProfileNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(AssetPath("walkers"), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

WalkerProfile LoadWalkerProfile(const std::string& name, const std::string& referring_file, int line) {
  const auto names = WalkerProfileNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    ThrowInputError(referring_file, line, "walker.profile", "unknown profile '" + name + "' (allowed: " + list + ")");
  }
  YamlMap m = YamlMap::LoadFile(AssetPath("walkers/" + name + ".yaml"));
  WalkerProfile p;
  p.name = m.String("name", name);
  p.preferred_speed = m.RequiredNumber("preferred_speed", Range::Between(0.1, 2.5));
  p.source = m.String("source", "");
  m.Finish();
  return p;
}

}  // namespace etasim
