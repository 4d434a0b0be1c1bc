#pragma once
// Walker profiles (assets/walkers/*.yaml): who wears the device. The trial issue adds the
// response rules; the foundation needs the preferred speed for `render --walk`.

#include <string>
#include <vector>

namespace etasim {

struct WalkerProfile {
  std::string name;
  /** Preferred (comfortable) walking speed, m/s. */
  double preferred_speed = 1.0;
  /** Where the speed comes from. */
  std::string source;
};

/// Loads assets/walkers/<name>.yaml; an unknown name is an InputError listing the profiles.
WalkerProfile LoadWalkerProfile(const std::string& name, const std::string& referring_file = "",
                                int line = 0);
/// Names of the shipped profiles.
std::vector<std::string> WalkerProfileNames();

}  // namespace etasim
