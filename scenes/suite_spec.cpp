#include "scenes/suite_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scenes/asset_paths.h"
#include "scenes/device_preset.h"
#include "scenes/input_error.h"
#include "scenes/sha256.h"
#include "scenes/yaml_reader.h"

namespace etasim {
namespace {

// Where the built-in suites live: beside the assets folder, in the source tree's scenes/suites.
std::string SuiteDir() {
  return (std::filesystem::path(AssetDir()).parent_path() / "scenes" / "suites").string();
}

// A list of strings (or one string) at `key`; `fallback` when absent. Lines per element.
std::vector<std::pair<std::string, int>> StringList(YamlMap& m, const std::string& key,
                                                    const std::vector<std::string>& fallback) {
  std::vector<std::pair<std::string, int>> out;
  if (!m.Has(key)) {
    for (const auto& f : fallback) out.emplace_back(f, m.line());
    return out;
  }
  const YAML::Node n = m.node()[key];
  if (n.IsScalar()) return {{n.as<std::string>(), m.LineOf(key)}};
  if (!n.IsSequence() || n.size() == 0)
    m.Fail(key, DescribeNode(n) + " is not a non-empty list of names");
  for (const auto& e : n) {
    if (!e.IsScalar() || e.as<std::string>().empty())
      ThrowInputError(m.file(), int(e.Mark().line) + 1,
                      m.path().empty() ? key : m.path() + "." + key,
                      DescribeNode(e) + " is not a name");
    out.emplace_back(e.as<std::string>(), int(e.Mark().line) + 1);
  }
  return out;
}

std::string Stem(const std::string& scenario) {
  return scenario == "default" ? scenario : std::filesystem::path(scenario).stem().string();
}

}  // namespace

bool SuiteExpect::Holds(double v) const {
  if (!std::isfinite(v)) return false;
  if (op == "<=") return v <= bound;
  if (op == ">=") return v >= bound;
  if (op == "<") return v < bound;
  return v > bound;
}

SuiteExpect ParseSuiteExpect(const std::string& text, const std::string& file, int line,
                             const std::string& key) {
  SuiteExpect e;
  e.text = text, e.file = file, e.line = line;
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  auto bad = [&](const std::string& why) {
    ThrowInputError(file, line, key,
                    "'" + text + "' " + why +
                        " (allowed: 'FIGURE OP NUMBER' or 'METRIC - baseline OP NUMBER', "
                        "OP one of <= >= < >, e.g. 'collisions.mean <= 0.2')");
  };
  if (words.size() == 5 && words[1] == "-" && words[2] == "baseline") {
    e.paired = true;
    words.erase(words.begin() + 1, words.begin() + 3);
  }
  if (words.size() != 3) bad("is not a threshold");
  e.figure = words[0], e.op = words[1];
  if (e.op != "<=" && e.op != ">=" && e.op != "<" && e.op != ">") bad("has no comparison");
  char* end = nullptr;
  e.bound = std::strtod(words[2].c_str(), &end);
  if (end == words[2].c_str() || *end != '\0' || !std::isfinite(e.bound))
    bad("does not end in a finite number");
  return e;
}

size_t SuiteSpec::trials() const {
  size_t n = 0;
  for (const auto& c : cases) n += size_t(c.walkers);
  return n;
}

uint64_t SuiteCaseSeed(uint64_t seed, int replicate) {
  // splitmix64 (Steele et al. 2014) of the suite seed, then of the replicate.
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  // Trial seeds are JSON numbers: keep them exact in a double (< 2^53).
  return mix(mix(seed) ^ uint64_t(replicate)) >> 11;
}

std::vector<std::string> SuiteNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(SuiteDir(), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

SuiteSpec LoadSuite(const std::string& name_or_path) {
  const auto names = SuiteNames();
  std::string path;
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    path = SuiteDir() + "/" + name_or_path + ".yaml";
  } else {
    const std::string ext = std::filesystem::path(name_or_path).extension().string();
    if (name_or_path.find('/') == std::string::npos && ext != ".yaml" && ext != ".yml")
      ThrowInputError("suite", 0, "",
                      "'" + name_or_path + "' is not a built-in suite (allowed: " +
                          JoinNames(names) + ", or a .yaml file)");
    path = name_or_path;
  }
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    ThrowInputError(path, 0, "", "cannot read the suite file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSuite(text.str(), path);
}

SuiteSpec ParseSuite(const std::string& text, const std::string& file) {
  YamlMap root = YamlMap::LoadString(text, file);
  SuiteSpec s;
  std::error_code ec;
  s.file = std::filesystem::weakly_canonical(file, ec).string();
  if (ec) s.file = file;
  s.sha256 = Sha256Hex(text);
  s.name = root.String("name", std::filesystem::path(file).stem().string());
  s.description = root.String("description", "");
  s.seed = uint64_t(root.Number("seed", 1, Range::Between(0, 9007199254740992.0)));
  const int walkers = root.Integer("walkers", 4, Range::Between(1, 10000));
  std::vector<SuiteExpect> common;
  for (const auto& [t, line] : StringList(root, "expect", {}))
    common.push_back(ParseSuiteExpect(t, file, line, "expect"));
  std::vector<YamlMap> groups = root.MapList("groups");
  if (groups.empty()) root.Fail("groups", "missing (a list of groups, each with its scenarios)");
  const auto presets = DevicePresetNames();
  std::set<std::string> ids, group_names;
  int gi = 0;
  for (YamlMap& g : groups) {
    ++gi;
    const std::string group = g.String("name", "g" + std::to_string(gi));
    if (!group_names.insert(group).second)
      g.Fail("name", "'" + group + "' names two groups (allowed: a unique name)");
    if (!g.Has("scenarios")) g.Fail("scenarios", "missing (a list of scenario files, or default)");
    std::vector<std::string> scenarios;
    for (const auto& [name, line] : StringList(g, "scenarios", {})) {
      if (name == "default") {
        scenarios.push_back(name);
        continue;
      }
      const std::string resolved = ResolveUserPath(name, file);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(resolved, ec))
        ThrowInputError(file, line, g.path() + ".scenarios",
                        "no such scenario file '" + name + "'");
      // Absolute: shards started from other folders write the same manifest
      // (sim/study/suite_runner.h).
      scenarios.push_back(std::filesystem::weakly_canonical(resolved, ec).string());
    }
    std::vector<std::string> devices;
    for (const auto& [name, line] : StringList(g, "devices", {"scenario"})) {
      if (name != "scenario" && name != "none" &&
          std::find(presets.begin(), presets.end(), name) == presets.end())
        ThrowInputError(file, line, g.path() + ".devices",
                        "'" + name + "' is not a device preset (allowed: " + JoinNames(presets) +
                            ", scenario, none)");
      devices.push_back(name);
    }
    std::vector<std::string> profiles;
    for (const auto& [name, line] : StringList(g, "profiles", {"scenario"}))
      profiles.push_back(name);
    const int replicates = g.Integer("replicates", 1, Range::Between(1, 1000));
    const int group_walkers = g.Integer("walkers", walkers, Range::Between(1, 10000));
    const std::string baseline = g.String("baseline", "");
    if (!baseline.empty() && std::find(devices.begin(), devices.end(), baseline) == devices.end())
      g.Fail("baseline", "'" + baseline + "' is not one of the group's devices (allowed: " +
                             JoinNames(devices) + ")");
    std::vector<SuiteExpect> expects = common;
    for (const auto& [t, line] : StringList(g, "expect", {}))
      expects.push_back(ParseSuiteExpect(t, file, line, g.path() + ".expect"));
    for (const auto& e : expects)
      if (e.paired && baseline.empty())
        ThrowInputError(e.file, e.line, g.path() + ".expect",
                        "'" + e.text +
                            "' compares with a baseline but the group names none (allowed: set "
                            "baseline: DEVICE)");
    const bool cane_with_device = g.Bool("cane_with_device", true);
    // The published figures, each for every case of the group or only for one device's.
    std::vector<std::pair<SuitePaper, std::string>> paper;  // with its device ("" = all)
    std::vector<YamlMap> paper_maps;
    if (g.Has("paper") && g.node()["paper"].IsMap())
      paper_maps.push_back(g.Map("paper"));
    else
      paper_maps = g.MapList("paper");
    for (YamlMap& pm : paper_maps) {
      SuitePaper sp;
      sp.figure = pm.RequiredString("figure");
      sp.file = file, sp.line = pm.LineOf("figure");
      if (sp.figure.find_first_of(" \t") != std::string::npos)
        pm.Fail("figure", "'" + sp.figure +
                              "' is not a figure name (allowed: one name such as "
                              "walking_speed.mean)");
      sp.value = pm.RequiredNumber("value");
      sp.source = pm.RequiredString("source");
      const std::string device = pm.String("device", "");
      if (!device.empty() && std::find(devices.begin(), devices.end(), device) == devices.end())
        pm.Fail("device", "'" + device + "' is not one of the group's devices (allowed: " +
                              JoinNames(devices) + ")");
      pm.Finish();
      paper.emplace_back(sp, device);
    }
    g.Finish();
    for (const auto& scenario : scenarios)
      for (const auto& device : devices)
        for (const auto& profile : profiles)
          for (int r = 0; r < replicates; ++r) {
            SuiteCase c;
            c.group = group, c.scenario = scenario, c.device = device, c.profile = profile;
            c.replicate = r, c.walkers = group_walkers, c.seed = SuiteCaseSeed(s.seed, r);
            auto id_of = [&](const std::string& dev) {
              std::string id = group + "/" + Stem(scenario) + "/" + dev + "/" + profile;
              if (replicates > 1) id += "/r" + std::to_string(r + 1);
              return id;
            };
            c.id = id_of(device);
            c.is_baseline = !baseline.empty() && device == baseline;
            if (!baseline.empty() && !c.is_baseline) c.baseline = id_of(baseline);
            if (!c.is_baseline) c.expects = expects;
            c.no_cane = !cane_with_device && device != "none" && !c.is_baseline;
            for (const auto& [sp, dev] : paper)
              if (dev.empty() || dev == device) c.paper.push_back(sp);
            if (!ids.insert(c.id).second)
              g.Fail("scenarios",
                     "case '" + c.id +
                         "' appears twice (allowed: distinct scenarios, devices, profiles)");
            s.cases.push_back(std::move(c));
          }
  }
  root.Finish();
  return s;
}

}  // namespace etasim
