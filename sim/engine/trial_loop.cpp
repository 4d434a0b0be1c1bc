#include "sim/engine/trial_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "detectors/stereo_rectifier.h"
#include "scenes/yaml_reader.h"
#include "sensors/counter_rng.h"
#include "trials/body_probe.h"
#include "trials/contact_episodes.h"
#include "trials/long_cane.h"
#include "trials/trust_model.h"
#include "trials/walker_agent.h"

namespace etasim {
namespace {

/// The part of a frame the report draws (depth, or the left image of a stereo pair), copied:
/// a sensor may reuse its buffers for the next frame.
SensorFrame SnapshotOf(const SensorFrame& f) {
  SensorFrame s;
  s.index = f.index, s.timestamp = f.timestamp, s.intrinsics = f.intrinsics;
  s.depth = f.depth.clone();
  if (f.depth.empty()) s.left = f.left.clone();
  return s;
}

constexpr double kNearMiss = 0.3;     // m of clearance (docs/ARCHITECTURE.md §6.4)
constexpr double kSampleEvery = 0.1;  // s between path samples
// s between two feelings of a wall or a box the body keeps pushing against (held there, one
// hit): without them a walker held at a box would push on it unknowing until the time limit.
// About a bump's own stop (walker_agent.cpp: 0.5-1 s). A modelling choice, not fitted.
constexpr double kFeelPushAgain = 1.0;

// A bump, felt at once (the trial loop's touch percept): the agent stops, then steps around it.
Percept BumpOf(InstanceId id, double t) {
  Percept bump;
  bump.t = t;
  bump.source = Percept::Source::kTouch;
  bump.instance = id;
  bump.knows_distance = true;
  bump.meaning.cls = Warning::Class::kStationary;
  bump.meaning.level = Warning::Level::kNear;
  bump.meaning.distance = 0.1;
  return bump;
}

// The person of this trial: the profile with their own speed and reaction time.
WalkerProfile DrawIndividual(const WalkerProfile& p, uint64_t seed) {
  const CounterRng r(seed, HashString("individual"), 0);
  WalkerProfile w = p;
  w.preferred_speed = std::clamp(p.preferred_speed + p.speed_sd * r.Gaussian(0),
                                 0.5 * p.preferred_speed, 1.5 * p.preferred_speed);
  w.reaction_time = std::max(0.1, p.reaction_time + p.reaction_sd * r.Gaussian(1));
  w.stairs_speed = std::min(p.stairs_speed, w.preferred_speed);
  return w;
}

// m ahead the device warns of: the detector's `warning.far_max` (WarningOptions), within the
// sensor's range. While it gives no warning the walker takes that much as clear (speed law).
double WarnedRange(const TrialSetup& s) {
  double far = WarningOptions{}.far_max;
  if (s.detector_options && s.detector_options["warning"] &&
      s.detector_options["warning"]["far_max"])
    far = s.detector_options["warning"]["far_max"].as<double>();
  return std::min(far, MaxRange(s.sensor));
}

// The device's output side: which code plays now, under the encoding's update policy.
class Encoder {
 public:
  explicit Encoder(const Encoding& e) : e_(e) {}
  // A new warning from the detector at t. Returns the stimulus started now, if any.
  std::optional<Stimulus> OnWarning(const Warning& w, double t) {
    wanted_ = w;
    const std::string code = e_.CodeOf(w);
    if (active_) {
      const auto& pol = e_.policy();
      const bool change = code != active_code_;
      const bool urgent = e_.Urgency(w) > e_.Urgency(active_warning_);
      if (code.empty() || !change) return std::nullopt;
      if (pol.interrupt == UpdatePolicy::Interrupt::kOnChange ||
          (pol.interrupt == UpdatePolicy::Interrupt::kOnMoreUrgent && urgent))
        return Start(w, code, t);
      return std::nullopt;
    }
    if (code.empty() || t < last_end_ + e_.policy().gap) return std::nullopt;
    if (code == last_code_ && !e_.policy().repeat) return std::nullopt;
    return Start(w, code, t);
  }
  // Advances to t; returns the stimulus finished at or before t, if any (and restarts a
  // repeating code while its warning persists).
  std::optional<std::pair<Stimulus, double>> Update(double t, std::optional<Stimulus>* restarted) {
    if (!active_ || t < end_) return std::nullopt;
    active_ = false;
    last_end_ = end_;
    auto done = std::make_pair(current_, start_);
    const std::string code = e_.CodeOf(wanted_);
    if (!code.empty() && e_.policy().repeat && code == last_code_ &&
        t >= last_end_ + e_.policy().gap)
      *restarted = Start(wanted_, code, t);
    return done;
  }
  double last_end() const { return last_end_; }

 private:
  Stimulus Start(const Warning& w, const std::string& code, double t) {
    // A code cutting another one follows it as closely as if the cut one had played out: the
    // perception model's too-close effect sees a gap up to the cut code's intended end.
    if (active_) last_end_ = end_;
    current_ = e_.Encode(w);
    active_ = true, active_code_ = code, active_warning_ = w, start_ = t,
    end_ = t + current_.duration;
    last_code_ = code;
    return current_;
  }
  const Encoding& e_;
  bool active_ = false;
  Stimulus current_;
  std::string active_code_, last_code_;
  Warning active_warning_, wanted_;
  double start_ = 0, end_ = 0, last_end_ = -1e9;
};

}  // namespace

double DeviceLatency(const TrialSetup& s, const WalkerProfile& person) {
  Warning near;
  near.cls = Warning::Class::kStationary;
  near.level = Warning::Level::kNear;
  near.distance = 0.8;
  // The perceived code's reaction carries walking's dual-task cost, walking_rt x speed /
  // preferred speed (trials/perception_load.h); the law plans the walker's own pace, where it
  // is the whole walking_rt, as the cane's latency does (speed_law.h: CaneLatencyWhileWalking).
  return std::max(1.0 / s.rate, s.compute_time) + s.encoding->Encode(near).duration +
         person.reaction_time + person.perception_load.walking_rt;
}

WalkerSeeds SeedsOf(uint64_t seed, const std::string& scenario_sha, const std::string& device,
                    int index) {
  WalkerSeeds w;
  w.person =
      HashWords(seed, HashString(scenario_sha.c_str()), HashString("person"), uint64_t(index));
  w.device = HashWords(seed, HashString(scenario_sha.c_str()), HashString(device.c_str()),
                       uint64_t(index));
  return w;
}

DeviceMounting MountingOf(const TrialSetup& s) {
  return {s.mount.height, ChannelsOf(s.sensor), std::string(ModelName(s.sensor)),
          DeviceRectifier(s.sensor)};
}

std::unique_ptr<Detector> MakeTrialDetector(const TrialSetup& s) {
  std::optional<YamlMap> opts;
  if (s.detector_options)
    opts.emplace(s.detector_options, s.detector_file, "device.detector_options");
  return MakeDetector(s.detector, opts ? &*opts : nullptr, MountingOf(s), s.detector_file);
}

TrialOutcome RunTrial(const TrialSetup& s, int index, const WalkerSeeds& seeds) {
  const uint64_t seed = seeds.device;
  const auto wall0 = std::chrono::steady_clock::now();
  TrialOutcome out;
  TrialRecord& rec = out.record;
  rec.walker = index;
  rec.seed = seeds.person;
  rec.device_seed = seeds.device;
  rec.profile = s.profile.name;
  const WalkerProfile ind = DrawIndividual(s.profile, seeds.person);
  rec.preferred_speed = ind.preferred_speed;
  const Scenario& sc = *s.scenario;
  const Eigen::Vector2d start(sc.walker.start[0], sc.walker.start[1]),
      goal(sc.walker.goal[0], sc.walker.goal[1]);
  const double straight = (goal - start).norm();
  const double limit = s.time_limit > 0           ? s.time_limit
                       : sc.walker.time_limit > 0 ? sc.walker.time_limit
                                                  : 3 * straight / ind.preferred_speed + 30;

  RayCaster caster(s.geometry);
  BodyProbe probe(caster, ind);
  WalkerAgent agent(ind, *s.scene, start, goal, seeds.person, &probe);
  std::unique_ptr<Sensor> sensor;
  std::unique_ptr<Detector> detector;
  std::unique_ptr<Encoder> encoder;
  std::unique_ptr<PerceptionModel> perception;
  const bool device = s.device && s.encoding;
  if (device) {
    sensor = MakeSensor(s.sensor, seed);
    detector = MakeTrialDetector(s);
    encoder = std::make_unique<Encoder>(*s.encoding);
    PerceptionOptions po = s.perception;
    po.reaction_time = ind.reaction_time;
    po.reaction_sd = 0;  // the individual's own, drawn above
    po.error_scale = ind.error_scale;
    perception = std::make_unique<PerceptionModel>(*s.encoding, po);
    agent.SetDevicePreview(WarnedRange(s), DeviceLatency(s, ind));
  }
  LongCane cane(ind, seeds.person);

  std::multimap<double, Percept> due;  // percepts by the time the walker acts on them
  ContactEpisodes contacts;            // hits: contacts started (trials/contact_episodes.h)
  static_assert(kNearMiss >= kReleaseClearance, "the surroundings must show a contact's end");
  // Walls and boxes stop the body (people are walked through); what the body met on the way is
  // what the step tried to walk into, so the contacts are those of the attempted position.
  std::optional<std::map<InstanceId, Contact>> attempted;
  InstanceId pushed = 0;  // the thing the step pushed into and was held at (0: none)
  double next_feel_push = 0;
  agent.SetMotionLimit([&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, double heading) {
    attempted = probe.Surroundings(to, heading, s.scene->floor.HeightAt(to.y()), kNearMiss);
    double deepest = 0;
    for (const auto& [id, c] : *attempted)
      if (c.clearance < deepest && !s.scene->instances.at(id).moving)
        deepest = c.clearance, pushed = id;
    return probe.Reachable(from, to, heading, *attempted);
  });
  std::optional<std::pair<double, Detections>> pending;  // warning ready at .first
  double next_capture = 0, next_cane = 0, next_sight = 0, next_sample = 0;
  uint64_t frame = 0, perceive_counter = 0;
  Warning last_snapshot_warning;
  const CounterRng perception_stream(seed, HashString("perception"), 0);
  PerceptionLoad load(ind.perception_load);  // trials/perception_load.h
  TrustModel trust(ind.trust);               // trials/trust_model.h
  double t = 0;
  int step = 0;
  for (; t <= limit && !agent.done(); t = ++step * s.dt) {
    caster.SetTime(t);
    if (device) {
      // 1. The warning exists once the detector is done; the encoder may start a code.
      if (pending && t >= pending->first - 1e-9) {
        if (auto st = encoder->OnWarning(pending->second.warning, t)) {
          ++rec.metrics.warnings_sent;
          rec.events.push_back({t, TrialEvent::Type::kWarningSent, agent.position().x(),
                                agent.position().y(), 0, st->code});
        }
        pending.reset();
      }
      // 2. The sensor: a frame whenever the pipeline is free (a frame finished now frees it now).
      if (!pending && t >= next_capture - 1e-9) {
        const MountedCamera cam =
            MountCamera(s.mount, agent.X_WB(), agent.gait_phase(), agent.stride_hz());
        const Frame f = sensor->Capture(caster, cam, agent.X_WB(), t, frame++);
        Detections d = detector->Detect(f.observed);
        out.detection.push_back(Evaluate(d, f.truth, *s.scene, f.observed.intrinsics));
        out.depth.Add(CountValidDepth(f, s.sensor));
        if (int(rec.snapshots.size()) < s.snapshots && !(d.warning == last_snapshot_warning)) {
          rec.snapshots.push_back(
              {t, SnapshotOf(f.observed), d, MinRange(s.sensor), MaxRange(s.sensor), d.warning});
          last_snapshot_warning = d.warning;
        }
        const double latency = s.measured_compute_time ? d.total_ms / 1000 : s.compute_time;
        pending.emplace(t + latency, std::move(d));
        next_capture = std::max(t + 1.0 / s.rate, t + latency);
      }
      // 3. A code fully delivered is perceived (or misread, or missed); the walker acts after
      // its reaction time.
      std::optional<Stimulus> restarted;
      const double previous_end = encoder->last_end();
      if (auto finished = encoder->Update(t, &restarted)) {
        const auto& [stimulus, started] = *finished;
        load.Delivered(t);
        const uint64_t counter = perceive_counter++;
        const auto pc =
            perception->Perceive(stimulus, started, previous_end, perception_stream, counter,
                                 load.At(t, agent.speed() / ind.preferred_speed));
        if (pc.perceived) {
          ++rec.metrics.warnings_perceived;
          rec.events.push_back({pc.t, TrialEvent::Type::kWarningPerceived, agent.position().x(),
                                agent.position().y(), 0, pc.code});
          if (pc.misread) {
            ++rec.metrics.warnings_misread;
            rec.events.push_back({pc.t, TrialEvent::Type::kMisread, agent.position().x(),
                                  agent.position().y(), 0, stimulus.code + "->" + pc.code});
          }
          Percept p;
          p.meaning = pc.meaning;
          p.t = pc.t;
          p.knows_distance = s.encoding->ConveysDistance();
          p.knows_direction = s.encoding->ConveysDirection();
          // Where a percept becomes an action: trust decides whether, and how soon.
          const auto heed =
              trust.OnWarning(p.meaning, agent.position().y(), perception_stream, counter);
          p.t += heed.delay;
          if (heed.act)
            due.emplace(p.t, p);
          else if (heed.fresh)
            rec.events.push_back({pc.t, TrialEvent::Type::kWarningIgnored, agent.position().x(),
                                  agent.position().y(), 0, pc.code});
        }
      }
      if (restarted) {
        ++rec.metrics.warnings_sent;
        rec.events.push_back({t, TrialEvent::Type::kWarningSent, agent.position().x(),
                              agent.position().y(), 0, restarted->code});
      }
    }
    // The person's own senses.
    if (ind.cane && t >= next_cane) {
      next_cane = t + kCaneSweepPeriod;
      // The tip met something; the person feels it or not, once per encounter (long_cane.h).
      if (auto pc = probe.Cane(agent.position(), agent.heading(), agent.floor_height(), t)) {
        const LongCane::Touch touch = cane.Sweep(*pc, t);
        if (touch.felt) {
          pc->t = t + kCaneFeelTime;
          due.emplace(pc->t, *pc);
          trust.Update(agent.position().y(),
                       TrustModel::IsNews(*s.scene, pc->instance));  // found by the cane
          // One event per thing felt, not one per sweep.
          if (touch.first)
            rec.events.push_back({t, TrialEvent::Type::kCaneContact, agent.position().x(),
                                  agent.position().y(), int(pc->instance),
                                  std::string(ToString(pc->meaning.cls))});
        }
      }
    }
    if (ind.sighted && t >= next_sight) {
      next_sight = t + 0.1;
      if (auto pc = probe.Sight(agent.position(), agent.heading(), agent.floor_height(), t)) {
        pc->t = t + ind.reaction_time;
        due.emplace(pc->t, *pc);
      }
    }
    // A warning episode is confirmed by what the walker finds, or a false alarm once past it.
    if (trust.open()) {
      const bool found =
          trust.Found(probe, *s.scene, agent.position(), agent.heading(), agent.floor_height());
      if (trust.Update(agent.position().y(), found) == TrustModel::Resolution::kFalseAlarm)
        rec.events.push_back({t, TrialEvent::Type::kFalseAlarm, agent.position().x(),
                              agent.position().y(), 0,
                              "trust " + std::to_string(trust.trust()).substr(0, 4)});
    }
    while (!due.empty() && due.begin()->first <= t + 1e-9) {
      agent.Perceive(due.begin()->second);
      due.erase(due.begin());
    }
    // 4. Motion, then what the body touches.
    attempted.reset();
    pushed = 0;
    agent.Step(t, s.dt, rec.events);
    const auto around = attempted ? *attempted
                                  : probe.Surroundings(agent.position(), agent.heading(),
                                                       agent.floor_height(), kNearMiss);
    for (const Contact& c : contacts.Update(around, agent.position())) {
      const InstanceId id = c.instance;
      ++rec.metrics.collisions;
      rec.metrics.head_collisions += c.head;
      rec.events.push_back(
          {t, TrialEvent::Type::kCollision, agent.position().x(), agent.position().y(), int(id),
           std::string(ClassName(s.scene->instances.at(id).cls)) + (c.head ? " (head)" : "")});
      agent.Perceive(BumpOf(id, t));
      next_feel_push = t + kFeelPushAgain;
    }
    // Still pushing against it (the same contact, no new hit): felt again now and then.
    if (pushed && t >= next_feel_push) {
      agent.Perceive(BumpOf(pushed, t));
      next_feel_push = t + kFeelPushAgain;
    }
    if (t >= next_sample) {
      next_sample = t + kSampleEvery;
      rec.path.push_back(
          {t, agent.position().x(), agent.position().y(), agent.heading(), agent.speed()});
    }
  }
  rec.metrics.near_misses = contacts.NearMisses(kNearMiss);
  if (!agent.done())
    rec.events.push_back(
        {t, TrialEvent::Type::kTimeout, agent.position().x(), agent.position().y(), 0, ""});
  TrialMetrics& m = rec.metrics;
  m.time = t;
  m.falls = agent.fallen();
  m.reached_goal = agent.reached_goal();
  m.turned_back = agent.turned_back();
  m.distance = agent.distance_walked();
  for (const auto& e : rec.events) m.stops += e.type == TrialEvent::Type::kStop;
  // Speed is progress towards the goal per second (a detour or a stop costs speed).
  const double progress = straight - (goal - agent.position()).norm();
  m.walking_speed = t > 0 ? std::max(0.0, progress) / t : 0;
  m.ppws = 100 * m.walking_speed / ind.preferred_speed;
  m.path_efficiency = m.distance > 0 ? std::min(1.0, std::max(0.0, progress) / m.distance) : 0;
  std::stable_sort(rec.events.begin(), rec.events.end(),
                   [](const auto& a, const auto& b) { return a.t < b.t; });
  out.simulated_s = t;
  out.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace etasim
