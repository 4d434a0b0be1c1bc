#pragma once
// Collisions as an observer counts them (seed 004 Table II "obstacles hit": in the empty hallway
// the hits are the walls). A hit is the START of a contact of the body (or a rollator's frame)
// with a thing; the same thing counts again only once the body has come clear of it by
// kReleaseClearance, so a walker who bumps a wall, steps away and veers into it again later has
// hit it twice, while one who stays against it (sliding along it, or standing pressed to it)
// has hit it once. Coming clear is measured twice: the clearance (more than kReleaseClearance,
// or out of the surroundings) and the body's own move (more than kReleaseClearance from where it
// last touched the thing). The rays miss a thin chair leg at some headings: without the second,
// a walker standing against a chair and turning would "hit" it again at every step.
//
// Sliding along a wall is one contact however far it goes: there is no "new hit every so many
// metres along the wall". An observer sees one collision in a continuous rub, and a distance
// rule would make the count grow with how long one slides (a function of the agent's bump
// response, not of the device). Shorelining is not a contact at all: the cane, not the body,
// touches the wall then (trials/body_probe.h: Cane).
//
// Near misses stay per thing: one that came within the near-miss clearance and was never hit.

#include <map>
#include <vector>

#include "trials/body_probe.h"

namespace etasim {

/** m the body must come clear of a thing before touching it again is a new hit. 0.10 m: a
    step back or aside, more than the trial loop's largest move in one world step (1.5 m/s x
    0.05 s = 0.075 m), so a walker held at a wall (BodyProbe::Reachable) and pushing on does
    not flicker in and out of contact; less than the agent's bump response takes it off a wall
    (trials/walker_agent.cpp: back to its line). A modelling choice, not fitted. */
constexpr double kReleaseClearance = 0.10;

class ContactEpisodes {
 public:
  /// This step's surroundings of the body at `body` (BodyProbe::Surroundings with a margin of at
  /// least kReleaseClearance: a thing missing from them is clear by more). Returns the contacts
  /// that start now, one per thing: each is one hit.
  std::vector<Contact> Update(const std::map<InstanceId, Contact>& around,
                              const Eigen::Vector2d& body);
  /// Things that came within `near` m of the body and were never hit.
  int NearMisses(double near) const;
  /// Contacts started so far.
  int hits() const { return hits_; }

 private:
  struct Thing {
    bool touching = false;  ///< in contact now (not yet clear by kReleaseClearance)
    bool hit = false;       ///< ever hit
    Eigen::Vector2d last_touch = Eigen::Vector2d::Zero();  ///< m, the body when it last touched
    double closest = 1e9;                                  ///< m, the smallest clearance seen
  };
  std::map<InstanceId, Thing> things_;
  int hits_ = 0;
};

}  // namespace etasim
