#include "sim/study/encoding_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "scenes/device_preset.h"
#include "scenes/input_error.h"
#include "sim/engine/trial_runner.h"
#include "sim/report/html_text.h"
#include "trials/encoding.h"
#include "trials/perception.h"
#include "trials/trial_summary.h"

namespace etasim {
namespace {

using Matrix = std::vector<std::vector<double>>;

double Round(double v, double scale) {
  return std::round(v * scale) / scale;
}

nlohmann::json RoundedMatrix(const Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : m) {
    nlohmann::json row = nlohmann::json::array();
    for (double p : r) row.push_back(Round(p, 1e4));
    rows.push_back(row);
  }
  return rows;
}

// The metrics compared closed-loop, with their labels and units.
struct MetricSpec {
  const char* key;
  const char* label;
  const char* unit;
};
constexpr MetricSpec kMetrics[] = {
    {"collisions", "collisions", "per walker"},
    {"head_collisions", "  of them head", "per walker"},
    {"falls", "falls", "per walker"},
    {"near_misses", "near misses", "per walker"},
    {"walking_speed", "walking speed", "m/s"},
    {"ppws", "PPWS", "% of preferred"},
    {"time", "time", "s"},
};

double MetricOf(const TrialRecord& r, const std::string& key) {
  const TrialMetrics& m = r.metrics;
  if (key == "collisions") return m.collisions;
  if (key == "head_collisions") return m.head_collisions;
  if (key == "falls") return m.falls;
  if (key == "near_misses") return m.near_misses;
  if (key == "walking_speed") return m.walking_speed;
  if (key == "ppws") return m.ppws;
  return m.time;
}

// Paired mean difference b - a over the same walkers, with its t interval (not clipped at 0:
// a difference may be negative) and the paired t test.
nlohmann::json PairedDifference(const std::vector<TrialRecord>& a,
                                const std::vector<TrialRecord>& b, const std::string& key) {
  std::vector<double> va, vb;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    va.push_back(MetricOf(a[i], key)), vb.push_back(MetricOf(b[i], key));
  return ToJson(PairedT(va, vb));
}

}  // namespace

void EncodingComparisonOptions::Validate() const {
  if (encodings.empty())
    ThrowInputError("encodings compare", 0, "encodings", "give at least one encoding");
  if (walkers < 0) ThrowInputError("--walkers", 0, std::to_string(walkers), "must be >= 0");
  if (full_matrix_max_codes < 1)
    ThrowInputError("full_matrix_max_codes", 0, std::to_string(full_matrix_max_codes),
                    "must be >= 1");
  if (top_confusions < 0)
    ThrowInputError("top_confusions", 0, std::to_string(top_confusions), "must be >= 0");
}

std::optional<std::string> DevicePresetOfArm(const std::string& arm) {
  constexpr std::string_view kPrefix = "device:";
  if (arm.rfind(kPrefix, 0) == 0) return arm.substr(kPrefix.size());
  const auto presets = DevicePresetNames();
  if (std::find(presets.begin(), presets.end(), arm) == presets.end()) return std::nullopt;
  const auto encodings = Encoding::BuiltinNames();
  if (std::find(encodings.begin(), encodings.end(), arm) != encodings.end())
    ThrowInputError(
        "encodings compare", 0, arm,
        "is both a device preset and an encoding: write device:" + arm + " for the preset");
  return arm;
}

namespace {

// An arm's prediction: its encoding's, named after the arm, with the preset it wears.
nlohmann::json PredictArm(const std::string& arm) {
  if (arm == "none") return {{"name", "none"}, {"modality", "none"}};
  const auto preset_name = DevicePresetOfArm(arm);
  if (!preset_name) return PredictEncoding(arm);
  const DevicePreset preset = LoadDevicePreset(*preset_name, "encodings compare");
  nlohmann::json e = PredictEncoding(preset.device.encoding);
  e["encoding"] = e["name"];
  e["name"] = preset.name;
  e["device"] = {{"preset", preset.name},
                 {"source", preset.source},
                 {"sensor", preset.device.sensor.model},
                 {"detector", preset.device.detector},
                 {"encoding", preset.device.encoding}};
  return e;
}

}  // namespace

nlohmann::json PredictEncoding(const std::string& name_or_path) {
  const Encoding e = Encoding::LoadByName(name_or_path, "encodings compare");
  const PerceptionModel trained(e, PerceptionOptions::Trained()),
      novice(e, PerceptionOptions::Novice());
  const auto& codes = trained.codes();
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0, dsum = 0;
  for (const auto& c : codes) {
    const double d = e.EncodeCode(c).duration;
    dmin = std::min(dmin, d), dmax = std::max(dmax, d), dsum += d;
  }
  struct Cell {
    double p;
    size_t i, j;
  };
  std::vector<Cell> cells;
  const Matrix& m = trained.confusion();
  for (size_t i = 0; i < m.size(); ++i)
    for (size_t j = 0; j < m[i].size(); ++j)
      if (i != j) cells.push_back({m[i][j], i, j});
  // Largest first; ties in file order, so the list is stable.
  std::stable_sort(cells.begin(), cells.end(),
                   [](const Cell& x, const Cell& y) { return x.p > y.p; });
  nlohmann::json top = nlohmann::json::array();
  for (size_t k = 0; k < std::min<size_t>(cells.size(), 8); ++k)
    top.push_back({{"delivered", codes[cells[k].i]},
                   {"perceived", trained.outcomes()[cells[k].j]},
                   {"p", Round(cells[k].p, 1e4)}});
  nlohmann::json accuracy = nlohmann::json::object();
  for (const auto& c : codes) accuracy[c] = Round(trained.Accuracy(c), 1e4);
  return {{"name", e.name()},
          {"file", e.file()},
          {"source", e.source()},
          {"modality", std::string(ToString(e.modality()))},
          {"actuators", e.actuators().size()},
          {"codes", codes},
          {"bits_per_code", Round(trained.BitsPerCode(), 1e3)},
          {"mutual_information_bits",
           {{"trained", Round(trained.MutualInformationBits(), 1e3)},
            {"novice", Round(novice.MutualInformationBits(), 1e3)}}},
          {"mean_accuracy",
           {{"trained", Round(trained.MeanAccuracy(), 1e4)},
            {"novice", Round(novice.MeanAccuracy(), 1e4)}}},
          {"accuracy", accuracy},
          {"delivery_s",
           {{"min", Round(dmin, 1e3)},
            {"mean", Round(dsum / double(codes.size()), 1e3)},
            {"max", Round(dmax, 1e3)}}},
          {"interrupt", std::string(ToString(e.policy().interrupt))},
          {"top_confusions", top},
          {"confusion",
           {{"rows", codes},
            {"columns", trained.outcomes()},
            {"trained", RoundedMatrix(m)},
            {"novice", RoundedMatrix(novice.confusion())}}}};
}

nlohmann::json CompareEncodings(const Scenario& scenario, const EncodingComparisonOptions& o,
                                const ProgressCallback& report) {
  o.Validate();
  ProgressCounter progress(report, size_t(o.walkers) * o.encodings.size());
  nlohmann::json j = {{"scenario", scenario.name}, {"walkers", o.walkers}};
  std::vector<nlohmann::json> predictions;
  for (const auto& name : o.encodings) predictions.push_back(PredictArm(name));
  if (o.device) (void)LoadDevicePreset(*o.device, "--device");
  // Plans first: every name, file and option is checked before the first walker runs.
  std::vector<TrialPlan> plans;
  if (o.walkers > 0) {
    for (const auto& name : o.encodings) {
      TrialOverrides ov;
      if (const auto preset = DevicePresetOfArm(name)) {
        ov.device = preset;  // the preset's own sensor, detector and encoding
      } else {
        ov.device = o.device;
        ov.encoding = name;
      }
      ov.walkers = o.walkers;
      ov.profile = o.profile;
      ov.seed = o.seed;
      plans.push_back(MakeTrialPlan(scenario, ov));
    }
    j["profile"] = plans.front().setup.profile.name;
    j["seed"] = plans.front().seed;
    j["detector"] = plans.front().setup.detector;
    if (o.device) j["device"] = *o.device;
  }
  std::vector<std::vector<TrialRecord>> records;
  ArmSummaries arms;
  for (size_t k = 0; k < plans.size(); ++k) {
    const auto outcomes = RunTrials(plans[k], progress.Part());
    const nlohmann::json results = ResultsJson(plans[k], outcomes, 0);
    records.emplace_back();
    for (const auto& oc : outcomes) records.back().push_back(oc.record);
    const TrialSummary summary = TrialSummary::Of(records.back());
    predictions[k]["trial"] = {{"summary", summary.ToJson()},
                               {"device", results["device"]},
                               {"realtime_factor", results["timing"]["realtime_factor"]}};
    if (results.contains("detection"))
      predictions[k]["trial"]["detection_frames"] = results["detection"]["frames"];
    arms.emplace_back(predictions[k]["name"].get<std::string>(), summary);
  }
  j["encodings"] = predictions;
  j["completion_warning"] = CompletionWarning(arms);
  nlohmann::json paired = nlohmann::json::array();
  for (size_t k = 1; k < records.size(); ++k) {
    nlohmann::json p = {{"a", o.encodings[0]}, {"b", o.encodings[k]}};
    for (const auto& m : kMetrics) p[m.key] = PairedDifference(records[0], records[k], m.key);
    paired.push_back(p);
  }
  j["paired"] = paired;
  return j;
}

std::string ConfusionCsv(const nlohmann::json& pr) {
  const auto& c = pr["confusion"];
  std::string out = "delivered";
  for (const auto& col : c["columns"]) out += "," + col.get<std::string>();
  out += "\n";
  for (size_t i = 0; i < c["rows"].size(); ++i) {
    out += c["rows"][i].get<std::string>();
    for (const auto& p : c["trained"][i]) out += Printf(",%.4f", p.get<double>());
    out += "\n";
  }
  return out;
}

std::string RenderComparisonHtml(const nlohmann::json& j) {
  std::string h;
  h +=
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>etasim: encodings "
      "compared</title><style>"
      "body{font:14px sans-serif;margin:2em;color:#222}table{border-collapse:collapse;margin:1em 0}"
      "td,th{border:1px solid #ccc;padding:3px 7px;text-align:right}th{background:#f3f3f3}"
      "td.l,th.l{text-align:left}.hm td{width:2.6em;font-size:11px;padding:2px}.hm "
      "th{font-size:11px;padding:2px}"
      ".v{writing-mode:vertical-rl;transform:rotate(180deg)}</style></head><body>";
  h += "<h1>Encodings compared</h1>";
  const auto& encs = j["encodings"];
  h += "<table><tr><th class=l></th>";
  for (const auto& e : encs) h += "<th>" + Esc(e["name"].get<std::string>()) + "</th>";
  h += "</tr>";
  // Rows of the prediction stay empty for "none" (no device: nothing to predict).
  auto row = [&](const std::string& label, auto cell, bool trial_row = false) {
    h += "<tr><td class=l>" + Esc(label) + "</td>";
    for (const auto& e : encs)
      h += "<td>" + (trial_row || e.contains("codes") ? cell(e) : std::string("\u2013")) + "</td>";
    h += "</tr>";
  };
  row("modality", [](const nlohmann::json& e) { return Esc(e["modality"].get<std::string>()); });
  row("actuators",
      [](const nlohmann::json& e) { return std::to_string(e["actuators"].get<int>()); });
  row("codes", [](const nlohmann::json& e) { return std::to_string(e["codes"].size()); });
  row("bits per code",
      [](const nlohmann::json& e) { return Fmt(e["bits_per_code"].get<double>(), 2); });
  row("information, trained (bits)", [](const nlohmann::json& e) {
    return Fmt(e["mutual_information_bits"]["trained"].get<double>(), 2);
  });
  row("information, novice (bits)", [](const nlohmann::json& e) {
    return Fmt(e["mutual_information_bits"]["novice"].get<double>(), 2);
  });
  row("mean accuracy, trained", [](const nlohmann::json& e) {
    return Fmt(100 * e["mean_accuracy"]["trained"].get<double>(), 1) + "%";
  });
  row("delivery time (s) min / mean / max", [](const nlohmann::json& e) {
    const auto& d = e["delivery_s"];
    return Fmt(d["min"].get<double>(), 2) + " / " + Fmt(d["mean"].get<double>(), 2) + " / " +
           Fmt(d["max"].get<double>(), 2);
  });
  if (!encs.empty() && encs[0].contains("trial")) {
    row(
        "device (sensor + detector)",
        [](const nlohmann::json& e) {
          const auto& d = e["trial"]["device"];
          return d.is_null() ? std::string("none")
                             : Esc(d["sensor"].get<std::string>() + " + " +
                                   d["detector"].get<std::string>());
        },
        true);
    // Completion first: the other rows compare walks only as far as the arms completed alike.
    for (const auto& [key, label] : CompletionRows())
      row(
          std::string(label) + " (% of walkers, Wilson 95%)",
          [&](const nlohmann::json& e) {
            return Esc(ProportionText(e["trial"]["summary"]["completion"], key));
          },
          true);
    for (const auto& m : kMetrics)
      row(
          std::string(m.label) + " (" + m.unit + ")",
          [&](const nlohmann::json& e) {
            const auto& s = e["trial"]["summary"][m.key];
            return Fmt(s["mean"].get<double>(), 2) + " [" + Fmt(s["ci95"][0].get<double>(), 2) +
                   ", " + Fmt(s["ci95"][1].get<double>(), 2) + "]";
          },
          true);
  }
  h += "</table>";
  if (j.contains("completion_warning") && !j["completion_warning"].get<std::string>().empty())
    h += "<p style=\"color:#b00\"><b>" + Esc(j["completion_warning"].get<std::string>()) +
         "</b></p>";
  // Why walkers did not reach the goal, per encoding.
  for (const auto& e : encs)
    if (e.contains("trial"))
      for (const auto& why : NotReachedLines(e["trial"]["summary"]))
        h += "<p>" + Esc(e["name"].get<std::string>()) + ": " + Esc(why) + "</p>";
  if (j.contains("profile"))
    h += "<p>Closed loop: scenario " + Esc(j["scenario"].get<std::string>()) + ", " +
         std::to_string(j["walkers"].get<int>()) + " walkers (" +
         Esc(j["profile"].get<std::string>()) +
         ") per encoding, the same people with each (95% intervals).</p>";
  if (j.contains("paired") && !j["paired"].empty()) {
    h += "<h2>Paired differences (same walkers, b - a, 95% interval, paired t test "
         "p)</h2><table><tr><th class=l>a</th><th class=l>b</th>";
    for (const auto& m : kMetrics) h += "<th>" + Esc(m.label) + "</th>";
    h += "</tr>";
    for (const auto& p : j["paired"]) {
      h += "<tr><td class=l>" + Esc(p["a"].get<std::string>()) + "</td><td class=l>" +
           Esc(p["b"].get<std::string>()) + "</td>";
      for (const auto& m : kMetrics) {
        const auto& d = p[m.key];
        h += "<td>" + Fmt(d["mean"].get<double>(), 2) + " [" + Fmt(d["ci95"][0].get<double>(), 2) +
             ", " + Fmt(d["ci95"][1].get<double>(), 2) + "]" +
             (d["p"].is_number() ? ", " + PValueText(d["p"]) : std::string()) + "</td>";
      }
      h += "</tr>";
    }
    h += "</table>";
  }
  for (const auto& e : encs) {
    if (!e.contains("confusion")) continue;
    const auto& c = e["confusion"];
    h += "<h2>" + Esc(e["name"].get<std::string>()) + ": predicted confusion, trained user</h2>";
    h += "<p>P(perceived | delivered). " + Esc(e["source"].get<std::string>()) +
         "</p><table class=hm><tr><th></th>";
    for (const auto& col : c["columns"])
      h += "<th><span class=v>" + Esc(col.get<std::string>()) + "</span></th>";
    h += "</tr>";
    for (size_t i = 0; i < c["rows"].size(); ++i) {
      h += "<tr><th class=l>" + Esc(c["rows"][i].get<std::string>()) + "</th>";
      for (const auto& p : c["trained"][i]) {
        const double v = p.get<double>();
        const int shade = int(std::lround(255 * (1 - std::sqrt(std::clamp(v, 0.0, 1.0)))));
        h += Printf("<td style=\"background:rgb(%d,%d,255);color:%s\">%s</td>", shade, shade,
                    v > 0.4 ? "#fff" : "#222", v >= 0.005 ? Fmt(100 * v, 0).c_str() : "");
      }
      h += "</tr>";
    }
    h += "</table>";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace etasim
