#include "sim/study/calibrate_file.h"

#include "scenes/input_error.h"
#include "scenes/yaml_reader.h"
#include "sim/report/html_text.h"
#include "sim/study/calibrate_figures.h"

namespace etasim {
namespace {

Calibration Read(YamlMap m) {
  Calibration c;
  const std::string sets = m.RequiredString("fitted_on");
  for (size_t a = 0; a < sets.size();) {
    size_t b = sets.find(',', a);
    if (b == std::string::npos) b = sets.size();
    std::string id = sets.substr(a, b - a);
    id.erase(0, id.find_first_not_of(' '));
    id.erase(id.find_last_not_of(' ') + 1);
    // A held-out set here would mean a value tuned on a test figure: refused like --fit.
    c.fitted_on.push_back(
        FindFitSet(id, m.file() + ":" + std::to_string(m.LineOf("fitted_on")) + ": fitted_on").id);
    a = b + 1;
  }
  c.walkers = m.Integer("walkers", c.walkers, Range::Between(1, 1e6));
  c.loss = m.Number("loss", c.loss, Range::AtLeast(0));
  YamlMap p = m.Map("parameters");
  if (!p.node().IsMap() || p.node().size() == 0)
    ThrowInputError(m.file(), m.LineOf("parameters"), "parameters",
                    "missing or empty (allowed: a map of free parameters: " +
                        JoinNames(FreeParameterKeys()) + ")");
  for (const auto& kv : p.node()) {
    const std::string key = kv.first.as<std::string>();
    const FreeParameter& f =
        FindFreeParameter(key, m.file() + ":" + std::to_string(p.LineOf(key)) + ": parameters");
    c.values[key] = p.RequiredNumber(key, Range::Between(f.lo, f.hi));
  }
  p.Finish();
  m.Finish();
  return c;
}

}  // namespace

Calibration ParseCalibration(const std::string& text, const std::string& file) {
  return Read(YamlMap::LoadString(text, file));
}

Calibration LoadCalibration(const std::string& path) {
  return Read(YamlMap::LoadFile(path));
}

std::string CalibrationYaml(const Calibration& c) {
  std::string out =
      "# etasim calibrate: fitted values of the walker model's free parameters\n"
      "# (trials/free_parameters.h). Apply: etasim reproduce trials --calibration FILE\n";
  out += "fitted_on: \"" + JoinNames(c.fitted_on) + "\"\n";
  out += "walkers: " + std::to_string(c.walkers) + "\n";
  out += Printf("loss: %.6g\n", c.loss);
  out += "parameters:\n";
  for (const auto& [k, v] : c.values) out += Printf("  %s: %.6g\n", k.c_str(), v);
  return out;
}

}  // namespace etasim
