#pragma once
// What the walker's body, cane and eyes touch or see, by ray casting the same scene the sensor
// sees (moving people included): body and head contacts (collisions), clearances (near
// misses), the long cane's floor-level sweep, and a sighted person's view. A rollator user's
// frame (WalkerProfile::frame_width, frame_depth) is part of the body: its contacts are hits.

#include <Eigen/Core>
#include <map>
#include <optional>

#include "sensors/ray_caster.h"
#include "trials/percept.h"
#include "trials/walker_profile.h"

namespace etasim {

struct Contact {
  InstanceId instance = 0;
  double clearance = 0;  ///< m from the body surface (negative: overlap)
  bool head = false;     ///< only the head touches (the body below is clear): a sign, a shelf
};

class BodyProbe {
 public:
  BodyProbe(const RayCaster& caster, const WalkerProfile& profile);

  /// Nearest surface of every instance within `margin` of the body (floor, ceiling, stairs,
  /// handrails excluded: walking on and holding them is not a collision).
  std::map<InstanceId, Contact> Surroundings(const Eigen::Vector2d& p, double heading,
                                             double floor_z, double margin) const;
  /// Something the body standing at p would be inside of or overlap (0: nothing): a walker's
  /// start and goal must be free. Vertical rays through the body's cylinder catch the inside of
  /// large things that the outward rays of Surroundings never reach.
  InstanceId Overlap(const Eigen::Vector2d& p, double floor_z) const;
  /// m: the deepest overlap (a negative clearance) of the body with a thing that does not move
  /// (walls, obstacles; not people or swinging doors, Scene's `moving`) in `around`; 0: clear.
  double Penetration(const std::map<InstanceId, Contact>& around) const;
  /// Where the body gets to stepping from `from` to `to` (facing `heading`): `to`, unless the
  /// body would be pushed into a thing that does not move (`at_to`: Surroundings at `to`). Then
  /// it slides along the thing (the step's part along y or along x, when that is most of the
  /// step: the scenes' walls and boxes are axis-aligned, scenes/corridor.cpp) or, head-on, is
  /// set back 8 cm from `from` (a recoil), or stays at `from` if that is no clearer. People
  /// and swinging doors are passed through (the walker and they do not push each other).
  Eigen::Vector2d Reachable(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double heading,
                            const std::map<InstanceId, Contact>& at_to) const;
  /// The cane's sweep: the nearest thing below cane_height within cane_reach ahead, and
  /// whether the floor drops within reach.
  std::optional<Percept> Cane(const Eigen::Vector2d& p, double heading, double floor_z,
                              double t) const;
  /// A sighted person's view: the nearest obstacle, wall or stairs ahead within sight range.
  std::optional<Percept> Sight(const Eigen::Vector2d& p, double heading, double floor_z,
                               double t) const;

  /// How the person explores a way round what is in front of them (docs/ARCHITECTURE.md §6).
  struct Scan {
    double max_height =
        0.5;  ///< m: the cane finds what reaches below its height; touch and eyes everything
    double range = 1.3;       ///< m ahead the new lane must be free
    int prefer_side = 1;      ///< +1 right (+x), -1 left: tried first at every offset
    double max_offset = 1.2;  ///< m: the widest step considered
    /// m between the lanes tried: hands and cane feel an edge continuously, so this is the
    /// lane test's resolution, not a behaviour (a rollator's 0.8 m lane in a 0.85 m gap fits
    /// only 5 cm of lane centres: WalkerAgent passes a finer step).
    double step = 0.1;
  };
  /// The world x of the nearest free walking lane (+y) from p: the body can slide sideways to
  /// it and then walk `range` ahead without touching anything below `max_height`. nullopt: no
  /// such lane within max_offset (blocked). The walking direction is +y (docs/ARCHITECTURE.md §3).
  std::optional<double> FindOpening(const Eigen::Vector2d& p, double floor_z,
                                    const Scan& scan) const;

 private:
  bool Ignored(InstanceId id) const;
  /// The smallest clearance to a thing that does not move in `around`, at most `cap`.
  double StaticClearance(const std::map<InstanceId, Contact>& around, double cap) const;
  /// Adds what a rollator's frame (WalkerProfile::frame_*) touches or passes within margin.
  void FrameContacts(const Eigen::Vector2d& p, double heading, double floor_z, double margin,
                     std::map<InstanceId, Contact>& out, std::map<InstanceId, double>& body) const;
  const RayCaster& caster_;
  WalkerProfile w_;
};

}  // namespace etasim
