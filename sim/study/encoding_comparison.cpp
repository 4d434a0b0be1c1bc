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

Matrix RoundedMatrix(const Matrix& m) {
  Matrix rows = m;
  for (auto& r : rows)
    for (double& p : r) p = Round(p, 1e4);
  return rows;
}

// The metrics compared closed-loop, with their labels and units: the HTML's and the printed
// table's.
struct MetricSpec {
  const char* key;
  const char* label;
  const char* unit;
  const char* table_label;
  MeanInterval TrialSummary::*summary;
};
constexpr MetricSpec kMetrics[] = {
    {"collisions", "collisions", "per walker", "collisions /walker", &TrialSummary::collisions},
    {"head_collisions", "  of them head", "per walker", "  of them head",
     &TrialSummary::head_collisions},
    {"falls", "falls", "per walker", "falls /walker", &TrialSummary::falls},
    {"near_misses", "near misses", "per walker", "near misses /walker", &TrialSummary::near_misses},
    {"walking_speed", "walking speed", "m/s", "walking speed m/s", &TrialSummary::walking_speed},
    {"ppws", "PPWS", "% of preferred", "PPWS %", &TrialSummary::ppws},
    {"time", "time", "s", "time s", &TrialSummary::time},
};
constexpr size_t kCollisions = 0, kWalkingSpeed = 4;  // kMetrics indices the table prints

// The trial value of a compared metric (TrialSummary::Metrics() holds each metric's).
double MetricOf(const TrialRecord& r, const MetricSpec& spec) {
  for (const auto& m : TrialSummary::Metrics())
    if (m.summary == spec.summary) return m.value(r.metrics);
  return std::nan("");
}

// Paired mean difference b - a over the same walkers, with its t interval (not clipped at 0:
// a difference may be negative) and the paired t test.
DifferenceTest PairedDifference(const std::vector<TrialRecord>& a,
                                const std::vector<TrialRecord>& b, const MetricSpec& spec) {
  std::vector<double> va, vb;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    va.push_back(MetricOf(a[i], spec)), vb.push_back(MetricOf(b[i], spec));
  return PairedT(va, vb);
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

// An arm before its trials: its encoding's prediction, named after the arm, with the preset it
// wears.
ComparisonArm PredictArm(const std::string& arm) {
  ComparisonArm a;
  if (arm == "none") {
    a.name = "none";
    return a;
  }
  const auto preset_name = DevicePresetOfArm(arm);
  if (!preset_name) {
    a.prediction = PredictEncoding(arm);
    a.name = a.prediction->name;
    return a;
  }
  const DevicePreset preset = LoadDevicePreset(*preset_name, "encodings compare");
  a.prediction = PredictEncoding(preset.device.encoding);
  a.name = preset.name;
  a.preset = ComparisonArm::Preset{preset.name, preset.source, preset.device.sensor.model,
                                   preset.device.detector, preset.device.encoding};
  return a;
}

}  // namespace

EncodingPrediction PredictEncoding(const std::string& name_or_path) {
  const Encoding e = Encoding::LoadByName(name_or_path, "encodings compare");
  const PerceptionModel trained(e, PerceptionOptions::Trained()),
      novice(e, PerceptionOptions::Novice());
  EncodingPrediction pr;
  pr.name = e.name(), pr.file = e.file(), pr.source = e.source();
  pr.modality = std::string(ToString(e.modality()));
  pr.interrupt = std::string(ToString(e.policy().interrupt));
  pr.actuators = int(e.actuators().size());
  pr.codes = trained.codes();
  pr.outcomes = trained.outcomes();
  double dmin = std::numeric_limits<double>::infinity(), dmax = 0, dsum = 0;
  for (const auto& c : pr.codes) {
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
  for (size_t k = 0; k < std::min<size_t>(cells.size(), 8); ++k)
    pr.top_confusions.push_back(
        {pr.codes[cells[k].i], pr.outcomes[cells[k].j], Round(cells[k].p, 1e4)});
  for (const auto& c : pr.codes) pr.accuracy.push_back(Round(trained.Accuracy(c), 1e4));
  pr.bits_per_code = Round(trained.BitsPerCode(), 1e3);
  pr.information_trained = Round(trained.MutualInformationBits(), 1e3);
  pr.information_novice = Round(novice.MutualInformationBits(), 1e3);
  pr.accuracy_trained = Round(trained.MeanAccuracy(), 1e4);
  pr.accuracy_novice = Round(novice.MeanAccuracy(), 1e4);
  pr.delivery_min_s = Round(dmin, 1e3);
  pr.delivery_mean_s = Round(dsum / double(pr.codes.size()), 1e3);
  pr.delivery_max_s = Round(dmax, 1e3);
  pr.trained = RoundedMatrix(m);
  pr.novice = RoundedMatrix(novice.confusion());
  return pr;
}

nlohmann::json EncodingPrediction::ToJson() const {
  nlohmann::json top = nlohmann::json::array();
  for (const auto& t : top_confusions)
    top.push_back({{"delivered", t.delivered}, {"perceived", t.perceived}, {"p", t.p}});
  nlohmann::json acc = nlohmann::json::object();
  for (size_t k = 0; k < codes.size(); ++k) acc[codes[k]] = accuracy[k];
  return {
      {"name", name},
      {"file", file},
      {"source", source},
      {"modality", modality},
      {"actuators", actuators},
      {"codes", codes},
      {"bits_per_code", bits_per_code},
      {"mutual_information_bits",
       {{"trained", information_trained}, {"novice", information_novice}}},
      {"mean_accuracy", {{"trained", accuracy_trained}, {"novice", accuracy_novice}}},
      {"accuracy", acc},
      {"delivery_s", {{"min", delivery_min_s}, {"mean", delivery_mean_s}, {"max", delivery_max_s}}},
      {"interrupt", interrupt},
      {"top_confusions", top},
      {"confusion",
       {{"rows", codes}, {"columns", outcomes}, {"trained", trained}, {"novice", novice}}}};
}

nlohmann::json ComparisonArm::ToJson() const {
  nlohmann::json j = {{"name", "none"}, {"modality", "none"}};
  if (prediction) j = prediction->ToJson();
  if (preset) {
    j["encoding"] = prediction->name;
    j["device"] = {{"preset", preset->preset},
                   {"source", preset->source},
                   {"sensor", preset->sensor},
                   {"detector", preset->detector},
                   {"encoding", preset->encoding}};
  }
  j["name"] = name;
  if (trial) {
    j["trial"] = {{"summary", trial->summary.ToJson()},
                  {"device", trial->device},
                  {"realtime_factor", trial->realtime_factor}};
    if (trial->detection_frames) j["trial"]["detection_frames"] = *trial->detection_frames;
  }
  return j;
}

nlohmann::json EncodingComparisonResult::ToJson() const {
  nlohmann::json j = {{"scenario", scenario}, {"walkers", walkers}};
  if (profile) j["profile"] = *profile;
  if (seed) j["seed"] = *seed;
  if (detector) j["detector"] = *detector;
  if (device) j["device"] = *device;
  j["encodings"] = nlohmann::json::array();
  for (const auto& a : arms) j["encodings"].push_back(a.ToJson());
  j["completion_warning"] = completion_warning;
  j["paired"] = nlohmann::json::array();
  for (const auto& p : paired) {
    nlohmann::json pj = {{"a", p.a}, {"b", p.b}};
    for (size_t m = 0; m < std::size(kMetrics); ++m)
      pj[kMetrics[m].key] = etasim::ToJson(p.differences[m]);
    j["paired"].push_back(pj);
  }
  return j;
}

EncodingComparisonResult CompareEncodings(const Scenario& scenario,
                                          const EncodingComparisonOptions& o,
                                          const ProgressCallback& report) {
  o.Validate();
  ProgressCounter progress(report, size_t(o.walkers) * o.encodings.size());
  EncodingComparisonResult c;
  c.scenario = scenario.name;
  c.walkers = o.walkers;
  for (const auto& name : o.encodings) c.arms.push_back(PredictArm(name));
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
    c.profile = plans.front().setup.profile.name;
    c.seed = plans.front().seed;
    c.detector = plans.front().setup.detector;
    c.device = o.device;
  }
  std::vector<std::vector<TrialRecord>> records;
  ArmSummaries summaries;
  for (size_t k = 0; k < plans.size(); ++k) {
    const auto outcomes = RunTrials(plans[k], progress.Part());
    // The trials' own results.json blocks this file repeats (not the summary: typed below).
    const nlohmann::json results = ResultsJson(plans[k], outcomes, 0);
    records.emplace_back();
    for (const auto& oc : outcomes) records.back().push_back(oc.record);
    ComparisonArm::Trial t;
    t.summary = TrialSummary::Of(records.back());
    t.device = results["device"];
    if (!t.device.is_null())
      t.sensor = t.device["sensor"].get<std::string>(),
      t.detector = t.device["detector"].get<std::string>();
    t.realtime_factor = results["timing"]["realtime_factor"];
    if (results.contains("detection")) t.detection_frames = results["detection"]["frames"];
    summaries.emplace_back(c.arms[k].name, t.summary);
    c.arms[k].trial = std::move(t);
  }
  c.completion_warning = CompletionWarning(summaries);
  for (size_t k = 1; k < records.size(); ++k) {
    EncodingComparisonResult::Paired p{o.encodings[0], o.encodings[k], {}};
    for (const auto& m : kMetrics)
      p.differences.push_back(PairedDifference(records[0], records[k], m));
    c.paired.push_back(std::move(p));
  }
  return c;
}

std::string ConfusionCsv(const EncodingPrediction& pr) {
  std::string out = "delivered";
  for (const auto& col : pr.outcomes) out += "," + col;
  out += "\n";
  for (size_t i = 0; i < pr.codes.size(); ++i) {
    out += pr.codes[i];
    for (double p : pr.trained[i]) out += Printf(",%.4f", p);
    out += "\n";
  }
  return out;
}

namespace {

// "0.35 [0.33,0.37]": a mean and its interval as the table prints it.
std::string MeanCell(const MeanInterval& s, const char* format) {
  return Printf(format, s.mean, s.lo, s.hi);
}

// A prediction cell of the printed table; "-" for an arm without a device.
std::string PredictionCell(const ComparisonArm& a, const std::string& what) {
  if (what == "modality") return a.prediction ? a.prediction->modality : "none";
  if (!a.prediction) return "-";
  const EncodingPrediction& e = *a.prediction;
  if (what == "codes") return std::to_string(e.codes.size()) + " on " + std::to_string(e.actuators);
  if (what == "bits") return Printf("%.2f", e.bits_per_code);
  if (what == "mi") return Printf("%.2f / %.2f", e.information_trained, e.information_novice);
  if (what == "acc")
    return Printf("%.1f%% / %.1f%%", 100 * e.accuracy_trained, 100 * e.accuracy_novice);
  return Printf("%.2f/%.2f/%.2f", e.delivery_min_s, e.delivery_mean_s, e.delivery_max_s);
}

}  // namespace

std::string MatrixText(const std::string& name, const EncodingPrediction& e) {
  std::string out =
      Printf("\n%s: predicted P(perceived | delivered), trained, %%\n%-16s", name.c_str(), "");
  for (size_t k = 0; k < e.outcomes.size(); ++k) out += Printf(" %5zu", k + 1);
  out += "\n";
  for (size_t i = 0; i < e.codes.size(); ++i) {
    out += Printf("%2zu %-13s", i + 1, e.codes[i].c_str());
    for (double p : e.trained[i]) {
      const double v = 100 * p;
      out += v < 0.5 ? std::string("     .") : Printf(" %5.0f", v);
    }
    out += "\n";
  }
  out += Printf("   (column %zu = missed)\n", e.outcomes.size());
  return out;
}

std::string EncodingComparisonResult::Table() const {
  std::string out;
  auto header = [&](const char* label) {
    out += Printf("%-30s", label);
    for (const auto& a : arms) out += Printf(" %22s", a.name.c_str());
    out += "\n";
  };
  auto line = [&](const char* label, auto cell) {
    out += Printf("%-30s", label);
    for (const auto& a : arms) out += Printf(" %22s", cell(a).c_str());
    out += "\n";
  };
  auto prediction = [&](const char* label, const char* what) {
    line(label, [&](const ComparisonArm& a) { return PredictionCell(a, what); });
  };
  header("predicted (layout only)");
  prediction("modality", "modality");
  prediction("codes on actuators", "codes");
  prediction("bits per code", "bits");
  prediction("information, trained/novice", "mi");
  prediction("mean accuracy, trained/novice", "acc");
  prediction("delivery s, min/mean/max", "delivery");
  for (const auto& a : arms) {
    if (!a.prediction) continue;
    if (a.prediction->codes.size() <= 12) {
      out += MatrixText(a.name, *a.prediction);
    } else {
      out += Printf("\n%s: top confusions (trained)\n", a.name.c_str());
      for (const auto& t : a.prediction->top_confusions)
        out += Printf("  %-18s -> %-18s %5.1f%%\n", t.delivered.c_str(), t.perceived.c_str(),
                      100 * t.p);
    }
  }
  if (arms.empty() || !arms[0].trial) return out;
  // The summaries as compare.json states them: the table shows the file's digits.
  std::vector<TrialSummary> s;
  for (const auto& a : arms) s.push_back(a.trial->summary.Rounded());
  out += "\n";
  char title[160];
  std::snprintf(title, sizeof title, "closed loop: %s, %d walkers", scenario.c_str(), walkers);
  header(title);
  line("device", [](const ComparisonArm& a) {
    return a.trial->device.is_null() ? std::string("none")
                                     : (a.trial->sensor + "+" + a.trial->detector).substr(0, 22);
  });
  // Completion first: the other rows compare walks only as far as the arms completed alike.
  for (size_t k = 0; k < CompletionRows().size(); ++k) {
    out += Printf("%-30s", CompletionRows()[k].second);
    for (const auto& sk : s) out += Printf(" %22s", ProportionText(sk.completion[k]).c_str());
    out += "\n";
  }
  for (const auto& m : kMetrics) {
    out += Printf("%-30s", m.table_label);
    for (const auto& sk : s)
      out += Printf(" %22s", MeanCell(sk.*m.summary, "%.2f [%.2f,%.2f]").c_str());
    out += "\n";
  }
  for (size_t k = 0; k < arms.size(); ++k)
    for (const auto& why : NotReachedLines(s[k]))
      out += Printf("%s: %s\n", arms[k].name.c_str(), why.c_str());
  for (const auto& p : paired) {
    const DifferenceTest c = Rounded(p.differences[kCollisions]),
                         v = Rounded(p.differences[kWalkingSpeed]);
    out += Printf(
        "paired, same walkers: %s - %s collisions %+.2f [%+.2f, %+.2f] %s, speed %+.3f m/s "
        "[%+.3f, %+.3f] %s\n",
        p.b.c_str(), p.a.c_str(), c.mean, c.lo, c.hi, PValueText(c.p).c_str(), v.mean, v.lo, v.hi,
        PValueText(v.p).c_str());
  }
  if (!completion_warning.empty()) out += completion_warning + "\n";
  return out;
}

std::string RenderComparisonHtml(const EncodingComparisonResult& j) {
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
  const auto& arms = j.arms;
  h += "<table><tr><th class=l></th>";
  for (const auto& a : arms) h += "<th>" + Esc(a.name) + "</th>";
  h += "</tr>";
  // Rows of the prediction stay empty for "none" (no device: nothing to predict).
  auto prediction_row = [&](const std::string& label, auto cell) {
    h += "<tr><td class=l>" + Esc(label) + "</td>";
    for (const auto& a : arms)
      h += "<td>" + (a.prediction ? cell(*a.prediction) : std::string("\u2013")) + "</td>";
    h += "</tr>";
  };
  using P = EncodingPrediction;
  prediction_row("modality", [](const P& e) { return Esc(e.modality); });
  prediction_row("actuators", [](const P& e) { return std::to_string(e.actuators); });
  prediction_row("codes", [](const P& e) { return std::to_string(e.codes.size()); });
  prediction_row("bits per code", [](const P& e) { return Fmt(e.bits_per_code, 2); });
  prediction_row("information, trained (bits)",
                 [](const P& e) { return Fmt(e.information_trained, 2); });
  prediction_row("information, novice (bits)",
                 [](const P& e) { return Fmt(e.information_novice, 2); });
  prediction_row("mean accuracy, trained",
                 [](const P& e) { return Fmt(100 * e.accuracy_trained, 1) + "%"; });
  prediction_row("delivery time (s) min / mean / max", [](const P& e) {
    return Fmt(e.delivery_min_s, 2) + " / " + Fmt(e.delivery_mean_s, 2) + " / " +
           Fmt(e.delivery_max_s, 2);
  });
  if (!arms.empty() && arms[0].trial) {
    // The summaries as compare.json states them.
    std::vector<TrialSummary> s;
    for (const auto& a : arms) s.push_back(a.trial->summary.Rounded());
    auto trial_row = [&](const std::string& label, auto cell) {
      h += "<tr><td class=l>" + Esc(label) + "</td>";
      for (size_t k = 0; k < arms.size(); ++k) h += "<td>" + cell(arms[k], s[k]) + "</td>";
      h += "</tr>";
    };
    trial_row("device (sensor + detector)", [](const ComparisonArm& a, const TrialSummary&) {
      return a.trial->device.is_null() ? std::string("none")
                                       : Esc(a.trial->sensor + " + " + a.trial->detector);
    });
    // Completion first: the other rows compare walks only as far as the arms completed alike.
    for (size_t k = 0; k < CompletionRows().size(); ++k)
      trial_row(std::string(CompletionRows()[k].second) + " (% of walkers, Wilson 95%)",
                [&](const ComparisonArm&, const TrialSummary& sk) {
                  return Esc(ProportionText(sk.completion[k]));
                });
    for (const auto& m : kMetrics)
      trial_row(std::string(m.label) + " (" + m.unit + ")",
                [&](const ComparisonArm&, const TrialSummary& sk) {
                  const MeanInterval& v = sk.*m.summary;
                  return Fmt(v.mean, 2) + " [" + Fmt(v.lo, 2) + ", " + Fmt(v.hi, 2) + "]";
                });
  }
  h += "</table>";
  if (!j.completion_warning.empty())
    h += "<p style=\"color:#b00\"><b>" + Esc(j.completion_warning) + "</b></p>";
  // Why walkers did not reach the goal, per encoding.
  for (const auto& a : arms)
    if (a.trial)
      for (const auto& why : NotReachedLines(a.trial->summary))
        h += "<p>" + Esc(a.name) + ": " + Esc(why) + "</p>";
  if (j.profile)
    h += "<p>Closed loop: scenario " + Esc(j.scenario) + ", " + std::to_string(j.walkers) +
         " walkers (" + Esc(*j.profile) +
         ") per encoding, the same people with each (95% intervals).</p>";
  if (!j.paired.empty()) {
    h += "<h2>Paired differences (same walkers, b - a, 95% interval, paired t test "
         "p)</h2><table><tr><th class=l>a</th><th class=l>b</th>";
    for (const auto& m : kMetrics) h += "<th>" + Esc(m.label) + "</th>";
    h += "</tr>";
    for (const auto& p : j.paired) {
      h += "<tr><td class=l>" + Esc(p.a) + "</td><td class=l>" + Esc(p.b) + "</td>";
      for (const auto& raw : p.differences) {
        const DifferenceTest d = Rounded(raw);  // as compare.json states it
        h += "<td>" + Fmt(d.mean, 2) + " [" + Fmt(d.lo, 2) + ", " + Fmt(d.hi, 2) + "]" +
             (std::isfinite(d.p) ? ", " + PValueText(d.p) : std::string()) + "</td>";
      }
      h += "</tr>";
    }
    h += "</table>";
  }
  for (const auto& a : arms) {
    if (!a.prediction) continue;
    const EncodingPrediction& e = *a.prediction;
    h += "<h2>" + Esc(a.name) + ": predicted confusion, trained user</h2>";
    h += "<p>P(perceived | delivered). " + Esc(e.source) + "</p><table class=hm><tr><th></th>";
    for (const auto& col : e.outcomes) h += "<th><span class=v>" + Esc(col) + "</span></th>";
    h += "</tr>";
    for (size_t i = 0; i < e.codes.size(); ++i) {
      h += "<tr><th class=l>" + Esc(e.codes[i]) + "</th>";
      for (const double v : e.trained[i]) {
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
