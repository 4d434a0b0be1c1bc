#include "trials/contact_episodes.h"

#include <algorithm>

namespace etasim {

std::vector<Contact> ContactEpisodes::Update(const std::map<InstanceId, Contact>& around,
                                             const Eigen::Vector2d& body) {
  std::vector<Contact> started;
  for (auto& [id, thing] : things_) {
    if (!thing.touching) continue;
    const auto c = around.find(id);
    // Out of the surroundings: clear by more than their margin, so clear by kReleaseClearance.
    const bool clear = c == around.end() || c->second.clearance > kReleaseClearance;
    if (clear && (body - thing.last_touch).norm() > kReleaseClearance) thing.touching = false;
  }
  for (const auto& [id, c] : around) {
    Thing& thing = things_[id];
    thing.closest = std::min(thing.closest, c.clearance);
    if (c.clearance >= 0) continue;
    thing.last_touch = body;
    if (thing.touching) continue;
    thing.touching = thing.hit = true;
    ++hits_;
    started.push_back(c);
  }
  return started;
}

int ContactEpisodes::NearMisses(double near) const {
  return int(std::count_if(things_.begin(), things_.end(), [&](const auto& kv) {
    return !kv.second.hit && kv.second.closest < near;
  }));
}

}  // namespace etasim
