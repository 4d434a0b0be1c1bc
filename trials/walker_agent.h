#pragma once
// A scripted person walking to a goal (docs/ARCHITECTURE.md §6): preferred speed, body, gait, and
// response rules to what they perceive — slow down, veer away from the indicated side, stop and
// scan, step around, turn back when blocked, and take stairs slowly once they know of them.
// Stepping down a stair or a drop they did not know of is a fall.
//
// The agent walks corridors along +y (docs/ARCHITECTURE.md §3): its walking line is the goal's x,
// and stepping around an obstacle means moving that line sideways until past it.

#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "sensors/counter_rng.h"
#include "trials/body_probe.h"
#include "trials/percept.h"
#include "trials/trial_record.h"
#include "trials/walker_profile.h"

namespace etasim {

class WalkerAgent {
 public:
  enum class Mode { kWalking, kStopped, kSidestepping, kDone };

  /// `individual` is the profile with this person's own speed and reaction time drawn.
  /// `probe` (may be null: no exploring) is how the person's cane, hands and eyes find a way
  /// round; it must outlive the agent.
  WalkerAgent(const WalkerProfile& individual, const Scene& scene, const Eigen::Vector2d& start,
              const Eigen::Vector2d& goal, uint64_t seed, const BodyProbe* probe = nullptr);

  /// The worn device warns of what lies within `range` m ahead of its sensor, `latency` s after
  /// it enters that range (frame, compute, code and reaction time): while it does not warn, the
  /// walker takes the way as clear that far (trials/speed_law.h). 0: no device.
  void SetDevicePreview(double range, double latency) {
    device_range_ = range, device_latency_ = latency;
  }
  /// Where a step from `from` towards `to` (facing `heading`) gets the body: the trial loop
  /// stops it at walls and obstacles (sim/engine/trial_loop.cpp, BodyProbe::Reachable). Unset:
  /// nothing stops it.
  using MotionLimit = std::function<Eigen::Vector2d(const Eigen::Vector2d& from,
                                                    const Eigen::Vector2d& to, double heading)>;
  void SetMotionLimit(MotionLimit limit) { limit_ = std::move(limit); }
  /// m/s: the speed the walking-speed law allows now (trials/speed_law.h), before the
  /// preferred-speed cap: the fastest of what the eyes, the cane, the device and the hands
  /// know to be clear ahead of the body's leading edge.
  double LawSpeed(double t) const;
  /// m from the body axis to the leading edge: the body, or a rollator's frame in front of it.
  double FrontReach() const { return std::max(w_.body_radius, w_.frame_depth); }
  /// m/s: the cane's law speed (CaneLawSpeed(profile, FrontReach()), trials/speed_law.h). Its
  /// inputs are fixed per walker, so it is computed once per distinct front, not every step.
  double CaneSpeed() const;

  /// Acts on a percept now (reaction time already spent by the caller).
  void Perceive(const Percept& p);
  /// Advances the walker by dt; appends stop, fall and goal events.
  void Step(double t, double dt, std::vector<TrialEvent>& events);

  Mode mode() const { return mode_; }
  bool done() const { return mode_ == Mode::kDone; }
  bool fallen() const { return fallen_; }
  bool reached_goal() const { return reached_; }
  bool turned_back() const { return turned_back_; }
  /// Why the walker turned back (empty while they have not): how many stops or scans got
  /// them nowhere, what the last percept was, and what the floor does ahead ("at stairs down").
  /// Recorded only: the reason is the kTurnedBack event's `what`, shown by the reports.
  const std::string& turn_back_reason() const { return turn_back_reason_; }
  const Eigen::Vector2d& position() const { return p_; }
  double heading() const { return heading_; }
  double speed() const { return v_; }
  double floor_height() const { return floor_z_; }
  double distance_walked() const { return walked_; }
  /// The x the walker is heading for (the walking line, or a way round an obstacle).
  double lateral_target() const { return lateral_target_; }
  /// Body pose X_WB: on the floor, facing along the heading.
  Eigen::Isometry3d X_WB() const;
  /// Gait phase (rad) and stride frequency (Hz, 0 standing) for the sensor mount.
  double gait_phase() const { return phase_; }
  double stride_hz() const;
  /// m: where the walker believes to be, laterally, minus where they are (veering).
  double lateral_error() const { return lat_err_; }
  /// Stairs ahead are known (a warning or the cane): no fall on them.
  bool knows_stairs() const { return stairs_known_; }

 private:
  /// How the person finds a way round: by exploring below max_height (cane, hands, eyes), by
  /// checking a device warning with the cane (and stepping aside blindly when the cane finds
  /// nothing: the thing is higher), or blindly by the profile's sidestep.
  enum class How { kExplore, kVerify, kBlind };
  /// Moves the walking line round an obstacle ending at obstacle_y, preferring `side` (+1
  /// right); `sidestep_now`: slide sideways before walking on. A `moving` obstacle (a person)
  /// passes by itself: stopping for it never counts towards turning back.
  /// Returns true when an exploration found no way round and a rollator user stepped aside
  /// blindly instead (the thing is then not passed).
  bool Avoid(int side, double obstacle_y, How how, double max_height, bool sidestep_now,
             bool moving);
  /// Side to step to when the percept says "in front": away from the nearer wall, else a coin.
  int FreeSide();
  double HalfWidth() const;
  /// m: the farthest the walking line goes from the corridor's middle.
  double LineLimit() const;
  /// The turn_back_reason() text for the current give-up.
  std::string TurnBackReason() const;
  /// A smart-walker user without a cane answers a directionless warning that holds them by
  /// turning the frame (RollatorOptions: heading search). True: the percept is the search's.
  bool HeadingSearch(const Percept& p, bool holds);
  /// The next heading of the search, or its end (found free, or given up) at time t.
  void AdvanceSearch(double t);
  /// The search's next sideways shuffle of the frame (RollatorOptions::search_shuffle_*); false
  /// when both ways are exhausted.
  bool NextShuffle();
  /// The way is blocked here: the search's end as a scan that found no way round.
  void GiveUpSearch();
  /// Cane and rollator at once (RollatorOptions::cane_probe_time): stops at the end of the
  /// probed stretch and sweeps the cane there.
  bool ProbesFromStops() const {
    return w_.cane && w_.frame_width > 0 && w_.rollator.cane_probe_time > 0;
  }
  /// At the end of a probe stop: the stretch ahead is known, and a side wall within the arc
  /// tells where the walker is (not which way they face).
  void FinishProbe(double t);
  /// True when what the probe stop found in the probed stretch is felt (a draw per stop).
  bool ProbeFeels();

  WalkerProfile w_;
  const Scene& scene_;
  const BodyProbe* probe_;
  Eigen::Vector2d p_, start_, goal_;
  double heading_ = 0, v_ = 0, phase_ = 0, walked_ = 0, floor_z_ = 0;
  Mode mode_ = Mode::kWalking;
  bool fallen_ = false, reached_ = false, turned_back_ = false;
  std::string turn_back_reason_;
  Percept last_percept_;  ///< the percept being acted on (for turn_back_reason_ only)
  // Response state.
  double stop_until_ = -1;
  // The speed law's inputs: what the device covers, and how far a warning left the way known.
  double device_range_ = 0, device_latency_ = 0;
  double warned_clear_y_ = 1e9;  ///< y up to which the last device warning leaves the way clear
  double warned_until_ = -1;     ///< s: that warning's hold on the walker (WalkerProfile::memory)
  double lateral_target_ = 0;
  int avoid_side_ = 0;                  ///< side of the current avoidance (0: none)
  double avoid_until_y_ = -1e9;         ///< back to the walking line past this y
  bool sidestep_ = false;               ///< slide sideways to lateral_target_ before walking on
  double episode_y_ = -1e9;             ///< y where the current run of scans started
  int futile_scans_ = 0;                ///< explorations that found no way round, since episode_y_
  int blind_stops_ = 0;                 ///< device-only stops since episode_y_
  bool busy_ = false;                   ///< the percept came while standing or stepping aside
  std::map<InstanceId, double> known_;  ///< explored things, and the y until which they are known
  bool stairs_known_ = false;
  double lat_err_ = 0;  ///< m: believed minus true lateral position (veering, WalkerProfile::veer)
  double heading_err_ = 0;  ///< rad: true minus intended walking direction (veering)
  double stairs_known_until_y_ = -1e9;
  // Heading search (RollatorOptions): the frame's turn from the believed forward, the step
  // (0: none; k: the k-th heading tried), when the current heading is judged, and when the
  // last warning that holds the walker came.
  double search_offset_ = 0;
  int search_k_ = 0;
  int search_side_ = 1;
  double search_heading_t_ = -1, search_judge_t_ = -1, search_warned_t_ = -1e9;
  // Its sideways shuffle: on (no heading was free), the direction (+1 right), the step count
  // in it, the believed x it started from and is heading for, and whether it has turned round.
  bool shuffling_ = false, shuffle_back_ = false;
  int shuffle_dir_ = 1, shuffle_n_ = 0;
  double shuffle_x0_ = 0, shuffle_x_ = 0;
  // Probing from stops: y up to which the cane found the way clear, and the stop's end.
  double probed_clear_y_ = -1e9;
  double probe_until_ = -1;
  uint64_t probes_ = 0;  ///< probe stops that found something (the draw's counter)
  // CaneSpeed()'s memo: the front it was computed for (NaN: not yet) and the speed.
  mutable double cane_front_ = std::numeric_limits<double>::quiet_NaN(), cane_speed_ = 0;
  CounterRng rng_;
  uint64_t steps_ = 0, coins_ = 0;
  MotionLimit limit_;
  bool felt_way_ = false;  ///< the side step under way goes to a lane touch found (Avoid)
};

}  // namespace etasim
