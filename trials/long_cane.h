#pragma once
// The long cane as a probabilistic detector (issue 13). The cane's geometry (trials/body_probe.h:
// what reaches below cane_height within cane_reach) says what the tip can meet; whether the
// person feels it is a draw per encounter: Kim & Emerson (2018, J. Visual Impairment &
// Blindness 112:435-446) measured long-cane obstacle detection of 55-66 %, 61.9 % for obstacles
// in the centre of the walking path and 55.4 % for those slightly off to the side. Walls across
// the way and the edge of a stair fill the whole sweep and are felt (WalkerProfile::
// cane_detect_large). An encounter missed stays missed: the tip passed over or beside the thing
// and the body meets it next.
//
// The draw is a pure function of (the person's seed, the instance, the encounter's index), from
// the counter RNG (sensors/counter_rng.h): the same for any --jobs or shard.

#include <map>

#include "sensors/counter_rng.h"
#include "trials/percept.h"
#include "trials/walker_profile.h"

namespace etasim {

/// s between the cane's sweeps (about two per second: one arc per step, ~0.5 s, swept both
/// ways) and s from the tip meeting something to the walker acting on it.
inline constexpr double kCaneSweepPeriod = 0.25;
inline constexpr double kCaneFeelTime = 0.3;

class LongCane {
 public:
  LongCane(const WalkerProfile& profile, uint64_t person_seed);

  /// Probability that the person feels a contact of this kind (by its class and its position
  /// in the sweep: centre or side).
  double DetectionProbability(const Percept& contact) const;

  struct Touch {
    bool felt = false;   ///< the person noticed it (this encounter's draw)
    bool first = false;  ///< the first sweep of a new encounter (for the event log)
  };
  /// A sweep at t whose tip met `contact` (BodyProbe::Cane). A new encounter with a thing
  /// begins after `kNewEncounter` s without meeting it.
  Touch Sweep(const Percept& contact, double t);

  static constexpr double kNewEncounter = 3.0;

 private:
  struct Encounter {
    double last_t = -1e9;
    uint64_t index = 0;
    bool felt = false;
  };
  WalkerProfile w_;
  CounterRng rng_;
  std::map<InstanceId, Encounter> encounters_;  ///< stairs and drops under id 0
};

}  // namespace etasim
