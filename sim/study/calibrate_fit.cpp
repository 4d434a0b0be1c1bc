#include "sim/study/calibrate_fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "scenes/input_error.h"
#include "sim/report/html_text.h"
#include "sim/study/trial_replication.h"

namespace etasim {

void CalibrateOptions::Validate() const {
  if (fit.empty())
    ThrowInputError("--fit", 0, "", "needs a fit set (allowed: " + JoinNames(FitSetIds()) + ")");
  for (const auto& s : fit) (void)FindFitSet(s, "--fit");
  if (params.empty())
    ThrowInputError("--params", 0, "",
                    "needs a free parameter (allowed: " + JoinNames(FreeParameterKeys()) + ")");
  for (const auto& p : params) (void)FindFreeParameter(p, "--params");
  if (walkers < 1) ThrowInputError("--walkers", 0, std::to_string(walkers), "must be >= 1");
  if (search.max_evaluations < 1)
    ThrowInputError("--max-evaluations", 0, std::to_string(search.max_evaluations), "must be >= 1");
  if (LossFigures(*this).empty())
    ThrowInputError("--fit", 0, JoinNames(fit),
                    "has no figure from an arm without a device (allowed: add --device-arms)");
}

std::vector<SeedFigure> LossFigures(const CalibrateOptions& o) {
  std::vector<SeedFigure> out;
  for (const auto& set : o.fit)
    for (const auto& f : FiguresOf(set))
      if (!f.arm.empty() && (o.device_arms || !ReplicationArmWearsDevice(f.arm))) out.push_back(f);
  return out;
}

ProfileValues ProfileFileValues(const std::vector<std::string>& params) {
  ProfileValues v;
  for (const auto& key : params) {
    const FreeParameter& p = FindFreeParameter(key, "--params");
    v[key] = LoadWalkerProfile(p.profiles.front()).*p.member;
  }
  return v;
}

namespace {

// Evaluated values on a grid of 0.001 in the parameter's unit: the values calibration.yaml
// states are then exactly the ones evaluated.
double OnGrid(double v) {
  return std::round(v * 1000) / 1000;
}

std::string ValuesText(const ProfileValues& v) {
  std::string s;
  for (const auto& [k, x] : v) s += (s.empty() ? "" : ", ") + k + " " + Fmt(x, 3);
  return s;
}

}  // namespace

CalibrationFit FitFreeParameters(const std::vector<SeedFigure>& figures, const ProfileValues& start,
                                 int walkers, const NelderMeadOptions& search,
                                 const std::function<void(const std::string&)>& log) {
  std::vector<std::string> keys, arms;
  std::vector<double> x0, lo, hi;
  for (const auto& [k, v] : start) {
    const FreeParameter& p = FindFreeParameter(k, "--params");
    keys.push_back(k);
    x0.push_back(v);
    lo.push_back(p.lo);
    hi.push_back(p.hi);
  }
  std::set<std::string> seen_arms;
  for (const auto& f : figures)
    if (seen_arms.insert(f.arm).second) arms.push_back(f.arm);
  std::map<ProfileValues, std::pair<double, nlohmann::json>> cache;
  CalibrationFit fit;
  double best = INFINITY;
  const auto t0 = std::chrono::steady_clock::now();
  auto loss = [&](const std::vector<double>& x) {
    TrialReplicationOptions o;
    o.walkers = walkers;
    for (size_t i = 0; i < keys.size(); ++i) o.calibration[keys[i]] = OnGrid(x[i]);
    if (auto it = cache.find(o.calibration); it != cache.end()) return it->second.first;
    nlohmann::json doc = {{"arms", nlohmann::json::object()}};
    for (const auto& arm : arms) doc["arms"][arm] = RunReplicationArm(arm, o, nullptr);
    double l = 0;
    for (const auto& f : figures) l += SquaredNormalisedDifference(f, Predicted(doc, f));
    cache[o.calibration] = {l, doc};
    best = std::min(best, l);
    if (log) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      log(Printf("calibrate: evaluation %zu/%d: %s -> loss %.3f (best %.3f), %.0f s", cache.size(),
                 search.max_evaluations, ValuesText(o.calibration).c_str(), l, best, s));
    }
    return l;
  };
  fit.start = start;
  for (auto& [k, v] : fit.start) v = OnGrid(v);
  fit.start_loss = loss(x0);
  const NelderMeadResult r = MinimiseNelderMead(loss, x0, lo, hi, search);
  for (size_t i = 0; i < keys.size(); ++i) fit.fitted[keys[i]] = OnGrid(r.x[i]);
  fit.loss = cache.at(fit.fitted).first;
  fit.fitted_doc = cache.at(fit.fitted).second;
  fit.evaluations = int(cache.size());
  return fit;
}

}  // namespace etasim
