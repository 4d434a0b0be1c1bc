#pragma once
// The walking-speed law (issue 13): a person walks at the speed at which they could still stop
// within what they know to be clear ahead. Knowing the way clear for D metres, with a latency
// t_r between something entering that preview and the start of braking, and a comfortable
// deceleration a, the stopping distance v t_r + v^2 / (2 a) must not exceed D:
//
//   v(D) = a (sqrt(t_r^2 + 2 D / a) - t_r),   capped by the preferred speed.
//
// So cane users walk slowly because the cane's preview is short, and a device that warns over
// metres lets them walk faster; a warning that leaves the path unknown shortens D (costs
// speed), and one that confirms the way clear gives it back.
//
// The cane's preview is not its reach. In the two-point touch technique (Hill & Ponder 1976;
// LaGrow & Long 2011) the tip taps the floor each time a heel strikes, on the side opposite
// that foot: one arc per step, each side tapped every other step. The arc crosses the walking
// line once per step, so between two passes what is known clear along the line is the tip's
// reach beyond the body's front less the step walked since the last pass, half a stride
// (scenes/person.h: StrideLength(v), which grows with v):
//
//   v t_r + v^2 / (2 a) + StrideLength(v) / 2 = reach - front          (CaneStoppingSpeed)
//
// The walking line, not the worst point of the path: the arc's ends (the shoulders' line) are
// crossed only every other step, a whole stride, and at that a 1 m cane could not carry
// seed 003's ~0.37 m/s at any deceleration (v (t_r + 0.375 s) < 0.33 m), so people do not plan
// for it; what the cane misses off the line is its lower detection off-centre (Kim & Emerson
// 2018, trials/long_cane.h). The latency is the trial loop's feel time of a cane contact
// (kCaneFeelTime) plus the dual-task cost of walking (PerceptionLoadOptions::walking_rt,
// trials/perception_load.h): the law is the walker's own pace in that place.

#include "trials/walker_profile.h"

namespace etasim {

/// m/s: the largest speed with v t_r + v^2 / (2 a) <= clear (0 when clear <= 0).
/// clear: m known clear ahead of the body's leading edge; latency: s from an obstacle entering
/// the preview to the start of braking; decel: m/s^2 comfortable deceleration (> 0).
double StoppingSpeed(double clear, double latency, double decel);

/// m: the stopping distance at speed v (the inverse of StoppingSpeed).
double StoppingDistance(double v, double latency, double decel);

/// m/s: the largest speed with StoppingDistance(v) + StrideLength(v, height) / 2 <= reach: a
/// two-point touch cane whose tip is `reach` m ahead of the body's leading edge (0 when even
/// the shortest step does not fit). height: m, the walker's (scales the stride).
double CaneStoppingSpeed(double reach, double latency, double decel, double height);

/// s from the cane's tip meeting something to the start of braking while walking:
/// kCaneFeelTime + the profile's perception_load.walking_rt.
double CaneLatencyWhileWalking(const WalkerProfile& w);

/// m/s: the cane's law speed for `w` (its cane_reach, height, comfortable_decel), its leading
/// edge `front` m ahead of the body axis (the body, or a rollator's frame).
double CaneLawSpeed(const WalkerProfile& w, double front);

}  // namespace etasim
