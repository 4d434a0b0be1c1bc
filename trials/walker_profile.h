#pragma once
// Walker profiles (assets/walkers/*.yaml): who wears the device, how fast they walk, how they
// sense the way (eyes, cane, device) and how they respond to what they perceive.

#include <numbers>
#include <string>
#include <vector>

#include "scenes/option_table.h"
#include "trials/perception_load.h"
#include "trials/trust_model.h"

namespace etasim {

/// How a rollator user (WalkerProfile::frame_width > 0) finds the way without sight: the
/// profile's `rollator:` section. Every value is an assumption (seed 004 describes the
/// behaviour, not its numbers); none is fitted.
struct RollatorOptions {
  /** Heading search (smart walker without a cane): a warning that says neither where nor which
      way (seed 004 section III: the handles' intensity only; section V: "the walker does not
      provide information ... which way to go") is answered by turning the frame in steps of
      search_step, alternately to either side and wider each time, holding each heading until
      the handles stay still for search_confirm s (after the device's own latency), then
      walking on along it; beyond search_max either way the way is taken as blocked. 0: no
      search (the blind side-step). */
  double search_step = 15 * std::numbers::pi / 180;
  double search_max = 90 * std::numbers::pi / 180;
  double search_confirm = 1.0;
  /** When no heading within search_max clears the handles, the walker turns the frame back to
      forward and shuffles it sideways, facing forward, search_shuffle_step m at a time (each
      step judged as a heading is: the device's latency, then search_confirm s of still
      handles), first towards the side the heading search began on, up to search_shuffle_span m
      from where the search began or until the frame meets a wall, then the other way as far. A gap
     is found where the detector's pass-through band clears the obstacle's edge. Only when both ways
     are exhausted is the way taken as blocked (a blind side-step, counted towards turning back as a
     scan that found no way round). 0: no shuffle (the heading search alone). */
  double search_shuffle_step = 0.04;
  double search_shuffle_span = 1.0;
  /** Cane and rollator at once (the Walker/Cane arm): seed 004 section I, "a common technique
      for walker users who are blind is to stop periodically and observe their surroundings
      using a white cane, which is slow, tedious". Both hands push the frame while walking, so
      the cane is not swept; at each stop it is swept for cane_probe_time s, ahead to
      cane_probe_reach m from the body axis and across the frame's width plus
      cane_arc_margin m each side; the walker then walks the probed stretch (the speed law) and
      stops again at its end. 0: the cane is swept while walking (WalkerProfile::cane_reach). */
  double cane_probe_time = 2.0;
  double cane_probe_reach = 1.4;
  double cane_arc_margin = 0.1;
  /** The probe stop looks: what reaches below cane_height into the probed stretch (the frame's
      lane, to cane_probe_reach) is felt with probability 1 - (1 - cane_detect_center)^
      cane_probe_arcs, each standing arc a draw of the walking cane's centre detection
      (WalkerProfile::cane_detect_center, Kim & Emerson 2018); felt, it is explored and stepped
      round as a cane contact, and the new lane is probed again before walking on. */
  int cane_probe_arcs = 2;

  static const OptionTable<RollatorOptions>& Table();
  void Validate() const;  ///< std::invalid_argument naming every bad field
};

struct WalkerProfile {
  std::string name;
  std::string source;  ///< where the numbers come from
  /** Preferred (comfortable) walking speed, m/s, and its spread between individuals. */
  double preferred_speed = 1.0;
  double speed_sd = 0.08;
  /** Body: shoulder half-width used for contact (m), height (m). */
  double body_radius = 0.22;
  double height = 1.75;
  /** Sees the way (sighted): perfect, immediate perception of everything within sight_range. */
  bool sighted = false;
  double sight_range = 6.0;
  /** A long cane sweeping the floor ahead: finds what reaches below cane_height within
      cane_reach (m), and drops; nothing above the knee (docs/ARCHITECTURE.md §6). */
  bool cane = false;
  double cane_reach = 1.0;
  double cane_height = 0.5;
  /** Probability that the person feels what the tip meets, per encounter (trials/long_cane.h):
      an obstacle in the centre of the sweep, one off to its side (Kim & Emerson 2018: 61.9 %
      and 55.4 %), and a wall across the way or a stair edge (fills the sweep). */
  double cane_detect_center = 0.619;
  double cane_detect_side = 0.554;
  double cane_detect_large = 1.0;
  /** A rollator (walker frame) pushed in front: frame_width (m) wide, its front frame_depth (m)
      ahead of the body axis. Anything the frame touches is a collision (seed 004 counts the
      walker's hits). 0 = no frame. */
  double frame_width = 0.0;
  double frame_depth = 0.0;
  /** Reaction time to a perceived code, s (mean and spread between individuals). */
  double reaction_time = 0.6;
  double reaction_sd = 0.12;
  /** 1 = trained (seed 000: 30 min training), > 1 multiplies misreadings (novice). */
  double error_scale = 1.0;
  /** The walking-speed law (trials/speed_law.h): m/s^2 of a comfortable deceleration to a
      stop, and m known clear ahead without any aid (a hand held out in front).
      comfortable_decel is a free parameter (fitted: trials/free_parameters.h). */
  double comfortable_decel = 0.4;
  double unaided_clear = 0.5;
  /** Response rules. */
  double scan_time = 1.5;      ///< s standing still after a near front warning or a cane contact
  double sidestep = 0.6;       ///< m lateral step around an obstacle in front
  double stairs_speed = 0.35;  ///< m/s on stairs after a stairs warning
  double memory = 2.5;         ///< s a percept guides the walker without being refreshed
  /** Veering without sight: the walking direction carries an undetected error (Kallie,
      Schrater & Legge 2007: errors of step direction, not of perception), a slow
      Ornstein-Uhlenbeck process with correlation time veer_time; the walker, steering by belief,
      drifts off the line as a smooth curve. `veer` is the drift's long-run size, m/sqrt(s):
      the lateral error's sd after T s of walking at the preferred speed tends to
      veer * sqrt(T - veer_time) (T >> veer_time); the heading error's sd is VeerHeadingSd().
      Blind and blindfolded walkers veer off a straight line (Guth & LaDuke 1994); a wall felt
      with the cane resets the lateral error, a bump into one both. 0 = keeps the line. `veer`
       is a free parameter (trials/free_parameters.h: `etasim calibrate` may fit it); every
       other key is sourced or an assumption. */
  double veer = 0.0;
  double veer_time = 10.0;  ///< s, the correlation time of that drift
  /** Perception under load and trust in the device: the profile's `perception_load:` and
      `trust:` sections (trials/perception_load.h, trials/trust_model.h). */
  PerceptionLoadOptions perception_load;
  TrustOptions trust;
  /** How a rollator user searches a heading and handles a cane with the frame: `rollator:`. */
  RollatorOptions rollator;

  void Validate() const;  ///< std::invalid_argument naming the field
};

/// rad: the stationary sd of a veering walker's heading error, veer / (v sqrt(2 veer_time)) at
/// the preferred speed v: an integrated Ornstein-Uhlenbeck heading of that sd has the long-run
/// lateral diffusion `veer` (WalkerProfile::veer).
double VeerHeadingSd(const WalkerProfile& p);

/// Loads assets/walkers/<name>.yaml, or a user's profile file (a name with '/' or ending in
/// .yaml, resolved against `referring_file` as ResolveUserPath does); an unknown name is an
/// InputError listing the profiles.
WalkerProfile LoadWalkerProfile(const std::string& name, const std::string& referring_file = "",
                                int line = 0);
/// Parses profile text; `file` names it in messages (and its stem is the default name).
WalkerProfile ParseWalkerProfile(const std::string& text, const std::string& file);
/// Names of the shipped profiles.
std::vector<std::string> WalkerProfileNames();

}  // namespace etasim
