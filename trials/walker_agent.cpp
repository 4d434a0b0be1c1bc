#include "trials/walker_agent.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/person.h"
#include "trials/long_cane.h"
#include "trials/speed_law.h"

namespace etasim {
namespace {

constexpr double kAccel = 0.7;       // m/s^2 speeding up (a comfortable gait start)
constexpr double kDecel = 2.0;       // m/s^2 stopping (a deliberate stop in ~2 steps)
constexpr double kTurnRate = 1.2;    // rad/s
constexpr double kSideSpeed = 0.35;  // m/s sliding sideways round an obstacle (short side steps)
constexpr double kLookAhead = 1.0;   // m: the walker steers towards its line this far ahead
constexpr double kGoalRadius = 0.4;
constexpr int kGiveUpScans = 3;       // explorations finding no way round before turning back
constexpr int kGiveUpBlindStops = 8;  // device-only stops without getting forward
constexpr double kProbeAgain = 0.05;  // m of probed way left ahead of the frame: stop, probe
// m beyond the frame's front a way found by shuffling is held before steering back to the
// walking line: the near level's 1 m (WarningOptions) and an item's depth (assumed 0.5 m).
constexpr double kPassNear = 1.5;
// m between the lanes an exploration tries (BodyProbe::Scan::step): hands and cane feel an edge
// continuously; 2.5 cm resolves the 5 cm of lane centres a rollator's 0.8 m lane has in a
// 0.85 m gap (the default 0.1 m missed them, and the walker walked on into the thing).
constexpr double kExploreStep = 0.025;

// Where an obstacle is, from a percept: its distance if told, else the middle of its level
// (WarningOptions: near < 1 m, medium < 2 m, far < 4 m).
double DistanceOf(const Percept& p) {
  if (p.knows_distance && p.meaning.distance > 0) return p.meaning.distance;
  switch (p.meaning.level) {
    case Warning::Level::kNear:
      return 0.8;
    case Warning::Level::kMedium:
      return 1.5;
    default:
      return 3.0;
  }
}

}  // namespace

WalkerAgent::WalkerAgent(const WalkerProfile& individual, const Scene& scene,
                         const Eigen::Vector2d& start, const Eigen::Vector2d& goal, uint64_t seed,
                         const BodyProbe* probe)
    : w_(individual),
      scene_(scene),
      probe_(probe),
      p_(start),
      start_(start),
      goal_(goal),
      rng_(seed, HashString("walker"), 0) {
  const Eigen::Vector2d d = goal - start;
  heading_ = std::atan2(-d.x(), d.y());
  lateral_target_ = start.x();
  floor_z_ = scene.floor.HeightAt(start.y());
}

Eigen::Isometry3d WalkerAgent::X_WB() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(p_.x(), p_.y(), floor_z_);
  X.rotate(Eigen::AngleAxisd(heading_, Eigen::Vector3d::UnitZ()));
  return X;
}

double WalkerAgent::stride_hz() const {
  return v_ > 0.05 ? v_ / StrideLength(v_, w_.height) : 0.0;
}

double WalkerAgent::HalfWidth() const {
  const double half_body = std::max(w_.body_radius, w_.frame_width / 2);  // a rollator is wider
  return scene_.corridor_width > 0 ? scene_.corridor_width / 2 - half_body - 0.05 : 1e9;
}

double WalkerAgent::LineLimit() const {
  return HalfWidth() - 0.1;
}  // not brushing the wall

int WalkerAgent::FreeSide() {
  // Already going round on that side: keep it, unless the line is at the wall there (the cane
  // or the hand meets it): then the way round is on the other side.
  if (avoid_side_ != 0)
    return avoid_side_ * lateral_target_ < LineLimit() - 0.05 ? avoid_side_ : -avoid_side_;
  // Where the walker believes to be: a veering walker without a cane at the wall does not know.
  const double x = p_.x() + lat_err_;
  if (scene_.corridor_width > 0 && std::abs(x) > 0.25 * HalfWidth()) return x > 0 ? -1 : 1;
  return rng_.Uniform(coins_++, 2) < 0.5 ? -1 : 1;  // nothing tells which side is free
}

bool WalkerAgent::Avoid(int side, double obstacle_y, How how, double max_height, bool sidestep_now,
                        bool moving) {
  // A new stop (not one while already standing, not for a person who will pass) counts
  // towards turning back unless the walker got forward since the first.
  const bool counts = sidestep_now && !busy_ && !moving;
  if (counts && p_.y() - episode_y_ > 0.5) episode_y_ = p_.y(), futile_scans_ = 0, blind_stops_ = 0;
  std::optional<double> opening;
  bool explored = false;
  if (how != How::kBlind && probe_) {
    BodyProbe::Scan scan;
    scan.prefer_side = side;
    scan.max_height = max_height;
    scan.range = w_.sighted ? std::clamp(obstacle_y - p_.y() + 0.5, 1.0, 3.0) : w_.cane_reach + 0.3;
    scan.max_offset = std::min(1.5, 2 * HalfWidth());
    if (w_.frame_width > 0) scan.step = kExploreStep;  // a frame's lane is the tight one
    opening = probe_->FindOpening(p_, floor_z_, scan);
    explored = true;
    // The device said "in front, near" but the cane finds the way clear: the thing is higher
    // than the cane reaches, so step aside anyway.
    if (how == How::kVerify && opening && std::abs(*opening - p_.x()) < 0.05)
      opening.reset(), explored = false;
  }
  const bool futile = explored && !opening;
  if (futile && counts) ++futile_scans_;  // no way round within reach
  // A rollator user who found no way round steps aside blindly: standing still, then walking
  // on, they pushed the frame into what they had just felt (seed004 obstacles). Walkers without
  // a frame keep the earlier rule (stand, walk on feeling it with the cane): not re-evaluated
  // against seed 003 here, whose figures it holds.
  const bool blind_after_futile = futile && w_.frame_width > 0;
  if (opening) {
    // The gap is felt where it is, relative to the body: the walker steers by belief. The
    // first free lane just clears the thing: the walker goes a lane step further, not to the
    // edge (a side-step stops within 1 cm of its aim).
    const double past = w_.frame_width > 0 && std::abs(*opening - p_.x()) > 0.05
                            ? (*opening > p_.x() ? kExploreStep : -kExploreStep)
                            : 0.0;
    lateral_target_ = *opening + past + lat_err_;
    if (std::abs(*opening - p_.x()) > 0.05) avoid_side_ = *opening > p_.x() ? 1 : -1;
  } else if (!futile || blind_after_futile) {
    // Nothing told where to go, or (a rollator) the exploration found no way round: a blind
    // step aside.
    if (counts && !futile) ++blind_stops_;
    const bool continuing = avoid_side_ == side && p_.y() < avoid_until_y_;
    // A blind step of `sidestep` from where the walker believes to be: lateral_target_ is a
    // believed position (Step steers and side-steps by belief), so a veered walker steps the
    // full step instead of none.
    const double base = continuing ? lateral_target_ : p_.x() + lat_err_;
    const double limit = LineLimit();
    lateral_target_ =
        std::clamp(base + side * w_.sidestep * (continuing ? 0.5 : 1.0), -limit, limit);
    avoid_side_ = side;
  }
  avoid_until_y_ = std::max(avoid_until_y_, obstacle_y + 0.8);
  const bool stepping = sidestep_now && std::abs(lateral_target_ - (p_.x() + lat_err_)) > 0.05;
  if (stepping) felt_way_ = opening.has_value();  // this side step goes where the way was felt
  sidestep_ = sidestep_ || stepping;
  if (!turned_back_ && (futile_scans_ >= kGiveUpScans || blind_stops_ >= kGiveUpBlindStops)) {
    turned_back_ = true;
    turn_back_reason_ = TurnBackReason();
  }
  return blind_after_futile;
}

std::string WalkerAgent::TurnBackReason() const {
  const Percept& pc = last_percept_;
  const char* source = pc.source == Percept::Source::kDevice  ? "device"
                       : pc.source == Percept::Source::kCane  ? "cane"
                       : pc.source == Percept::Source::kTouch ? "touch"
                                                              : "sight";
  // Categorical (no positions or distances) so that the reports can count walkers per reason.
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string r = std::to_string(futile_scans_ >= kGiveUpScans ? futile_scans_ : blind_stops_);
  r += futile_scans_ >= kGiveUpScans ? " scans found no way round"
                                     : " blind side-steps without getting forward";
  r += ", last on ";
  r += source;
  const std::string_view parts[] = {
      ToString(pc.meaning.cls), pc.knows_direction ? ToString(pc.meaning.direction) : "",
      ToString(pc.meaning.level), pc.meaning.head_height ? "head-height" : ""};
  for (std::string_view part : parts)
    if (!part.empty()) r += ' ', r += part;
  // What the floor does within 2 m ahead: the stairs the walker stood at, if any.
  for (double ahead = 0.1; ahead <= 2.0; ahead += 0.1) {
    const double dz = scene_.floor.HeightAt(p_.y() + ahead) - floor_z_;
    if (std::abs(dz) > 0.05) {
      r += dz < 0 ? " (at stairs down)" : " (at stairs up)";
      break;
    }
  }
  return r;
}

double WalkerAgent::LawSpeed(double t) const {
  const double front = FrontReach(), a = w_.comfortable_decel;
  // Without any aid the person walks with a hand held out in front (unaided_clear).
  double v = StoppingSpeed(w_.unaided_clear, w_.reaction_time, a);
  if (w_.sighted) v = std::max(v, StoppingSpeed(w_.sight_range - front, w_.reaction_time, a));
  // Probing from stops, the walker knows where the probed stretch ends: no latency.
  if (ProbesFromStops())
    v = std::max(v, StoppingSpeed(probed_clear_y_ - p_.y() - front, 0, a));
  else if (w_.cane)
    v = std::max(v, CaneSpeed());  // two-point touch (speed_law.h)
  if (device_range_ > 0) {
    double clear = device_range_ - front;
    if (t < warned_until_) clear = std::min(clear, warned_clear_y_ - p_.y() - front);
    v = std::max(v, StoppingSpeed(clear, device_latency_, a));
  }
  return v;
}

double WalkerAgent::CaneSpeed() const {
  // CaneLawSpeed bisects 60 times; its inputs (the profile, the front) are fixed per walker.
  const double front = FrontReach();
  if (!(front == cane_front_)) cane_front_ = front, cane_speed_ = CaneLawSpeed(w_, front);
  return cane_speed_;
}

void WalkerAgent::Perceive(const Percept& pc) {
  if (done()) return;
  last_percept_ = pc;
  const Warning& m = pc.meaning;
  const double t = pc.t;
  const double d = DistanceOf(pc);
  // What lies beyond the goal (the corridor's end wall) does not matter to the walker.
  if (p_.y() + d > goal_.y() + 0.3 && m.cls != Warning::Class::kNone) return;
  const bool front = !pc.knows_direction || m.direction == Warning::Direction::kFront;
  const int away = m.direction == Warning::Direction::kLeft    ? 1
                   : m.direction == Warning::Direction::kRight ? -1
                                                               : 0;
  const double obstacle_y = p_.y() + d;
  const bool device = pc.source == Percept::Source::kDevice;
  busy_ = t < stop_until_ || sidestep_;  // already standing to find a way round
  auto stop_for = [&](double s) { stop_until_ = std::max(stop_until_, t + s); };
  switch (m.cls) {
    case Warning::Class::kNone:
      // The device says the way is clear: what a warning took from the speed comes back.
      if (device) warned_until_ = -1;
      return;
    case Warning::Class::kStairsDown:
    case Warning::Class::kDrop:
    case Warning::Class::kStairsUp:
      // Stop at the edge, then go on slowly, knowing the stairs are there.
      if (!stairs_known_) stop_for(0.8);
      stairs_known_ = true;
      stairs_known_until_y_ = std::max(stairs_known_until_y_, obstacle_y + 4.0);
      return;
    case Warning::Class::kBlocked:
      if (d <= 1.5) {
        stop_for(w_.scan_time);
        Avoid(away ? away : FreeSide(), obstacle_y,
              !device   ? How::kExplore
              : w_.cane ? How::kVerify
                        : How::kBlind,
              device ? w_.cane_height : 2.5, true, false);
      }
      return;
    case Warning::Class::kStationary:
    case Warning::Class::kMoving:
      break;
  }
  switch (pc.source) {
    case Percept::Source::kSight:
      // Eyes: adjust the line well before, without stopping.
      if (d < 3.0) Avoid(away ? away : FreeSide(), obstacle_y, How::kExplore, 2.5, d < 0.8, false);
      return;
    case Percept::Source::kTouch:
      // A wall met while veering: now the walker knows where they are, and walks on along it.
      if (pc.instance && pc.instance < scene_.instances.size() &&
          scene_.instances[pc.instance].cls == SemanticClass::kWall) {
        // The contact says where the wall is, not which way the walker faces: a bump at one
        // point of the frame gives no angle, so the heading error stays (steering by the
        // corrected position takes the walker off the wall).
        lat_err_ = 0;
        stop_for(0.5);
        // Shuffling the frame sideways into the wall: that way is done, shuffle the other.
        if (shuffling_ && search_k_ > 0) {
          if (!shuffle_back_)
            shuffle_back_ = true, shuffle_dir_ = -shuffle_dir_, shuffle_n_ = 0;
          else
            shuffle_n_ = std::numeric_limits<int>::max() / 2;  // both ways done
          AdvanceSearch(t);
        }
        return;
      }
      // Bumped into it. A person moves on: step aside and let them pass; a thing: feel round it.
      stop_for(1.0);
      if (pc.instance) known_[pc.instance] = obstacle_y + 1.0;
      Avoid(away ? away : FreeSide(), obstacle_y,
            m.cls == Warning::Class::kMoving ? How::kBlind : How::kExplore, 2.5, true,
            m.cls == Warning::Class::kMoving);
      return;
    case Percept::Source::kCane:
      // The tip met something in reach: stop, explore its extent with the cane, step round.
      // While standing or stepping sideways the person is exploring already.
      // A thing already explored is passed by, not explored again. Standing to probe with the
      // cane (ProbesFromStops) is the moment to find it: what the tip meets then is acted on.
      if ((t < stop_until_ && !(probe_until_ >= 0 && t < probe_until_)) || sidestep_) return;
      if (auto k = known_.find(pc.instance); k != known_.end() && p_.y() < k->second) return;
      if (pc.instance) known_[pc.instance] = obstacle_y + 1.0;
      stop_for(w_.scan_time);
      // No way round found: the thing is not passed; the cane meeting it again is news.
      if (Avoid(away ? away : FreeSide(), obstacle_y,
                m.cls == Warning::Class::kMoving ? How::kBlind : How::kExplore, w_.cane_height,
                true, m.cls == Warning::Class::kMoving))
        known_.erase(pc.instance);
      return;
    case Percept::Source::kDevice:
      break;
  }
  // A warning that holds the walker: near, or medium while it has stopped them.
  const bool holds = front && m.cls != Warning::Class::kMoving &&
                     (m.level == Warning::Level::kNear || (pc.knows_distance && d < 1.0) ||
                      (m.level == Warning::Level::kMedium && v_ < 0.05));
  if (HeadingSearch(pc, holds)) return;
  // A device code: the person knows only what it conveys. The way is known clear only up to
  // the thing warned of (the speed law slows the walker) until the warning is `memory` s old.
  warned_clear_y_ = t < warned_until_ ? std::min(warned_clear_y_, obstacle_y) : obstacle_y;
  warned_until_ = t + w_.memory;
  // Stepping round what the cane or the hands found: the way is known by touch, and a code
  // that says otherwise waits (held at a chair, the belt's alternating turn-left / turn-right
  // moved a walker to and fro for 100 s where touch had found the way round).
  if (sidestep_ && felt_way_) return;
  const int side = away ? away : FreeSide();
  // Already off the line on the side away from it: stay off until past it.
  if (away != 0 && away == avoid_side_) avoid_until_y_ = std::max(avoid_until_y_, obstacle_y + 0.8);
  if (m.head_height ||
      (front && (m.level == Warning::Level::kNear || (pc.knows_distance && d < 1.0)))) {
    if (t >= stop_until_) stop_for(w_.scan_time);
    // Trust the device, check with the cane where there is one.
    Avoid(side, obstacle_y,
          w_.cane && m.cls != Warning::Class::kMoving ? How::kVerify : How::kBlind, w_.cane_height,
          true, m.cls == Warning::Class::kMoving);
  } else if (m.level != Warning::Level::kFar || (pc.knows_distance && d < 2.0)) {
    if (front || m.cls == Warning::Class::kMoving)
      Avoid(side, obstacle_y, How::kBlind, 0, false, false);
    else if (avoid_side_ == 0 && std::abs(p_.x() - lateral_target_) < 0.1)
      Avoid(side, obstacle_y, How::kBlind, 0, false, false);  // edge away from it
  } else if (front && avoid_side_ == 0) {
    // Far ahead: veer off the line early, without slowing (seed 003's users turned on the
    // belt's cue well before the obstacle). The belt mounted camera loses a head-height sign
    // from view as the walker closes in, so this early veer is all the warning it gets.
    Avoid(side, obstacle_y, How::kBlind, 0, false, false);
  }
}

bool WalkerAgent::HeadingSearch(const Percept& pc, bool holds) {
  const RollatorOptions& r = w_.rollator;
  if (w_.frame_width <= 0 || w_.cane || r.search_step <= 0 || pc.knows_direction) return false;
  if (search_k_ == 0) {
    // Stepping aside after a search that found nothing: the buzz is expected, step first.
    if (sidestep_) return true;
    if (!holds) return false;
    // First towards where the walker believes the corridor is wider, else a coin.
    const double x = p_.x() + lat_err_;
    search_side_ = scene_.corridor_width > 0 && std::abs(x) > 0.25 * HalfWidth()
                       ? (x > 0 ? 1 : -1)
                       : (rng_.Uniform(coins_++, 2) < 0.5 ? -1 : 1);
    search_warned_t_ = pc.t;
    // Turning replaces stepping aside: the search turns from the believed forward, not from a
    // side-step line the walker was steering to; 1 m on they steer back to their line.
    lateral_target_ = p_.x() + lat_err_;
    avoid_side_ = search_side_, avoid_until_y_ = p_.y() + 1.0;
    AdvanceSearch(pc.t);
    return search_k_ > 0;
  }
  if (holds) {
    search_warned_t_ = pc.t;
    // The handles still buzz at the new heading (a code from a frame taken after the turn):
    // turn on at once instead of waiting out the confirmation.
    if (pc.t > search_heading_t_ + device_latency_) AdvanceSearch(pc.t);
  }
  return true;  // while searching, the handles answer the search only
}

void WalkerAgent::AdvanceSearch(double t) {
  const RollatorOptions& r = w_.rollator;
  ++search_k_;
  double next = 0;
  if (!shuffling_) {
    // +1, -1, +2, -2, ... steps: alternately either side of the heading the search began at.
    const int n = (search_k_ + 1) / 2;
    next = (search_k_ % 2 ? search_side_ : -search_side_) * n * r.search_step;
    if (n * r.search_step > r.search_max + 1e-9) {
      // No free heading within reach of the turn: back to forward, and shuffle the frame
      // sideways along the thing until its edge leaves the device's view.
      next = 0;
      shuffling_ = true, shuffle_back_ = false;
      shuffle_dir_ = search_side_, shuffle_n_ = 0;
      shuffle_x0_ = shuffle_x_ = p_.x() + lat_err_;
    }
  }
  if (shuffling_ && !NextShuffle()) return GiveUpSearch();
  // Standing, the frame turns at the walker's turn rate and shuffles at the side-step speed;
  // the device then needs its latency before the handles tell of the new pose, and
  // search_confirm s of stillness say "free".
  const double turn_time = std::abs(next - search_offset_) / kTurnRate;
  const double slide_time =
      shuffling_ ? std::abs(shuffle_x_ - (p_.x() + lat_err_)) / kSideSpeed : 0.0;
  search_offset_ = next;
  search_heading_t_ = t + std::max(turn_time, slide_time);
  search_judge_t_ = search_heading_t_ + device_latency_ + r.search_confirm;
  stop_until_ = std::max(stop_until_, search_judge_t_);
}

bool WalkerAgent::NextShuffle() {
  const RollatorOptions& r = w_.rollator;
  if (r.search_shuffle_step <= 0) return false;
  // Out to the span, or until the frame meets a wall (Perceive turns the shuffle round): where
  // the walker believes the wall is can be off by their veer, and a gap may lie just there.
  for (;;) {
    ++shuffle_n_;
    const double x = shuffle_x0_ + shuffle_dir_ * shuffle_n_ * r.search_shuffle_step;
    if (shuffle_n_ * r.search_shuffle_step <= r.search_shuffle_span + 1e-9) {
      shuffle_x_ = lateral_target_ = x;
      return true;
    }
    if (shuffle_back_) return false;  // both ways done
    shuffle_back_ = true, shuffle_dir_ = -shuffle_dir_, shuffle_n_ = 0;
  }
}

void WalkerAgent::GiveUpSearch() {
  // No free heading and no free lane within the shuffle: the way is blocked here. Step aside
  // blindly, and count it towards turning back as an exploration that found no way round.
  search_k_ = 0, search_offset_ = 0, shuffling_ = false;
  if (p_.y() - episode_y_ > 0.5) episode_y_ = p_.y(), futile_scans_ = 0, blind_stops_ = 0;
  ++futile_scans_;
  busy_ = false;
  Avoid(FreeSide(), p_.y() + 0.8, How::kBlind, 0, true, false);
}

void WalkerAgent::FinishProbe(double t) {
  const RollatorOptions& r = w_.rollator;
  probed_clear_y_ = p_.y() + r.cane_probe_reach;
  // The arc covers the frame's width and a margin each side: a wall inside it is felt.
  const double reach = w_.frame_width / 2 + r.cane_arc_margin;
  if (scene_.corridor_width > 0 && scene_.corridor_width / 2 - std::abs(p_.x()) < reach)
    lat_err_ = 0;
  // The probe looks (RollatorOptions::cane_probe_arcs): is anything low in the frame's lane
  // within the probed stretch? (Already stepping round what the tip met: nothing new.)
  if (!probe_ || sidestep_) return;
  BodyProbe::Scan lane;
  lane.max_height = w_.cane_height, lane.max_offset = 0, lane.range = r.cane_probe_reach;
  if (probe_->FindOpening(p_, floor_z_, lane) || !ProbeFeels()) return;
  // Where it begins: the shortest stretch that is not free.
  double at = FrontReach();
  for (; at < r.cane_probe_reach; at += 0.1) {
    lane.range = at;
    if (!probe_->FindOpening(p_, floor_z_, lane)) break;
  }
  // Felt: explore it and step round, as a contact of the walking cane; the new lane is probed
  // before walking on (Step), so nothing ahead is known clear now.
  probed_clear_y_ = p_.y();
  last_percept_ = Percept{};
  last_percept_.t = t, last_percept_.source = Percept::Source::kCane;
  last_percept_.knows_distance = true, last_percept_.meaning.distance = at;
  last_percept_.meaning.cls = Warning::Class::kStationary;
  last_percept_.meaning.level = Warning::Level::kNear;
  stop_until_ = std::max(stop_until_, t + w_.scan_time);
  busy_ = false;
  const bool futile = Avoid(FreeSide(), p_.y() + at, How::kExplore, w_.cane_height, true, false);
  // A way round within a hand's width of here: walked onto while walking, probed as found.
  if (!futile && !sidestep_) probed_clear_y_ = p_.y() + r.cane_probe_reach;
}

bool WalkerAgent::ProbeFeels() {
  const double miss = std::pow(1 - w_.cane_detect_center, w_.rollator.cane_probe_arcs);
  return rng_.Uniform(probes_++, 4) >= miss;
}

void WalkerAgent::Step(double t, double dt, std::vector<TrialEvent>& events) {
  if (done()) return;
  ++steps_;
  if (turned_back_) {
    mode_ = Mode::kDone;
    events.push_back({t, TrialEvent::Type::kTurnedBack, p_.x(), p_.y(), 0, turn_back_reason_});
    return;
  }
  if (search_k_ > 0 && t >= search_judge_t_) {
    if (search_warned_t_ > search_heading_t_ + device_latency_) {
      AdvanceSearch(t);  // the handles still buzz at this heading
    } else {
      // Free: the walker takes this heading as the way on (the turn becomes part of their
      // walking direction, and regresses as the veer's does), and the way ahead as clear.
      heading_err_ += search_offset_;
      search_offset_ = 0, search_k_ = 0;
      warned_until_ = -1;
      if (shuffling_) {
        // A lane found by shuffling: walk on along it until past what was near in front.
        shuffling_ = false;
        lateral_target_ = p_.x() + lat_err_;
        avoid_side_ = shuffle_dir_;
        avoid_until_y_ = std::max(avoid_until_y_, p_.y() + FrontReach() + kPassNear);
      }
    }
  }
  if (ProbesFromStops()) {
    if (probe_until_ >= 0 && t >= probe_until_) probe_until_ = -1, FinishProbe(t);
    if (probe_until_ < 0 && t >= stop_until_ &&
        probed_clear_y_ - p_.y() - FrontReach() < kProbeAgain) {
      probe_until_ = t + w_.rollator.cane_probe_time;
      stop_until_ = std::max(stop_until_, probe_until_);
    }
  }
  if (!w_.sighted) {
    // Veering: the believed lateral position drifts (Ornstein-Uhlenbeck) while walking; a side
    // wall within the cane's sweep (+-40 deg at cane_reach) shows where the walker is.
    // The drift comes from an undetected error of the walking direction (Kallie, Schrater &
    // Legge 2007: variable and consistent errors of step direction), itself a slow
    // Ornstein-Uhlenbeck process: the path curves smoothly, as a pushed rollator does. (A
    // random walk of the lateral position itself, the earlier model, turned the heading by
    // 10-25 deg every few seconds: seed 004's walker Kinect then saw the hallway's walls cross
    // its +-0.4 m pass-through ahead, true warnings of a heading the people did not have.)
    // (veer 0: no drift, but a heading taken from a search still regresses.)
    if (v_ > 0.05) {
      const double noise = w_.veer > 0 ? VeerHeadingSd(w_) * std::sqrt(2 * dt / w_.veer_time) *
                                             rng_.Gaussian(steps_, 3)
                                       : 0.0;
      heading_err_ += -heading_err_ / w_.veer_time * dt + noise;
      lat_err_ += v_ * std::sin(heading_err_) * dt;  // the walker does not feel the drift
    }
    constexpr double kSweepHalfAngle = 0.7;  // rad
    if (w_.cane && !ProbesFromStops() && scene_.corridor_width > 0 &&
        scene_.corridor_width / 2 - std::abs(p_.x()) < w_.cane_reach * std::sin(kSweepHalfAngle))
      lat_err_ = 0;
  }
  if (avoid_side_ != 0 && p_.y() > avoid_until_y_)
    lateral_target_ = goal_.x(), avoid_side_ = 0, sidestep_ = false;
  double v_want = std::min(w_.preferred_speed, LawSpeed(t));
  if (stairs_known_) v_want = std::min(v_want, w_.stairs_speed);
  const bool stopping = t < stop_until_;
  if (stopping || sidestep_) v_want = 0;
  if (stopping) {
    if (mode_ != Mode::kStopped && v_ > 0.05)
      events.push_back({t, TrialEvent::Type::kStop, p_.x(), p_.y(), 0, ""});
    mode_ = Mode::kStopped;
  } else {
    mode_ = sidestep_ ? Mode::kSidestepping : Mode::kWalking;
  }
  Eigen::Vector2d next = p_;
  if (mode_ == Mode::kSidestepping && v_ < 0.05) {
    // Standing: slide sideways to the new line in short side steps.
    const double dx = lateral_target_ - (p_.x() + lat_err_);
    const double step = std::clamp(dx, -kSideSpeed * dt, kSideSpeed * dt);
    next.x() += step;
    if (std::abs(dx - step) < 0.01) {
      sidestep_ = false;
      if (ProbesFromStops()) probed_clear_y_ = -1e9;  // probe the new lane before walking it
    }
  } else {
    // Steer towards the line ahead, with a little heading wander (walkers without sight
    // drift; the cane and the walls bring them back).
    // Steered by where the walker believes to be (veering: off by lat_err_).
    // A rollator about to be shuffled sideways stays facing forward: turned towards the new
    // line while standing, its front corner would swing into the wall as it slides.
    const bool facing = w_.frame_width > 0 && (sidestep_ || (shuffling_ && search_k_ > 0));
    const Eigen::Vector2d aim(facing ? p_.x() + lat_err_ : lateral_target_, p_.y() + kLookAhead);
    const Eigen::Vector2d to = aim - Eigen::Vector2d(p_.x() + lat_err_, p_.y());
    const double want = std::atan2(-to.x(), to.y());
    // The walker believes to head heading_ - heading_err_ (veering).
    // A heading search turns the frame search_offset_ from that.
    double turn =
        std::remainder(want + heading_err_ + search_offset_ - heading_, 2 * std::numbers::pi);
    // (A rollator standing on its wheels does not wander: a search judges a still frame.)
    if (!w_.sighted && !(w_.frame_width > 0 && v_ < 0.05)) turn += 0.02 * rng_.Gaussian(steps_, 1);
    heading_ += std::clamp(turn, -kTurnRate * dt, kTurnRate * dt);
    v_ += std::clamp(v_want - v_, -kDecel * dt, kAccel * dt);
    next += v_ * dt * Eigen::Vector2d(-std::sin(heading_), std::cos(heading_));
    // The heading search's sideways shuffle, standing (RollatorOptions::search_shuffle_step).
    if (shuffling_ && search_k_ > 0) {
      const double dx = shuffle_x_ - (p_.x() + lat_err_);
      next.x() += std::clamp(dx, -kSideSpeed * dt, kSideSpeed * dt);
    }
  }
  if (limit_) {  // a wall or a box stops the body
    const Eigen::Vector2d held = limit_(p_, next, heading_);
    // A side step that meets it ends there: the walker's line is where they stand.
    if (sidestep_ && (held - next).norm() > 1e-6)
      sidestep_ = false, lateral_target_ = held.x() + lat_err_;
    next = held;
  }
  // The floor under the next step: a step down nobody warned about is a fall.
  const double z_next = scene_.floor.HeightAt(next.y());
  if (z_next < floor_z_ - 0.05 && !stairs_known_) {
    fallen_ = true;
    mode_ = Mode::kDone;
    events.push_back({t, TrialEvent::Type::kFall, next.x(), next.y(), 0, "drop"});
    return;
  }
  if (stairs_known_ && next.y() > stairs_known_until_y_) stairs_known_ = false;
  walked_ += (next - p_).norm();
  phase_ += 2 * std::numbers::pi * v_ * dt / StrideLength(std::max(v_, 0.1), w_.height);
  p_ = next;
  floor_z_ = z_next;
  if ((p_ - goal_).norm() < kGoalRadius || p_.y() > goal_.y()) {
    reached_ = true;
    mode_ = Mode::kDone;
    events.push_back({t, TrialEvent::Type::kGoal, p_.x(), p_.y(), 0, ""});
  }
}

}  // namespace etasim
