#include "trials/free_parameters.h"

#include <algorithm>
#include <stdexcept>

#include "scenes/input_error.h"

namespace etasim {

const std::vector<FreeParameter>& FreeParameters() {
  static const std::vector<FreeParameter> registry = {
      {"comfortable_decel",
       &WalkerProfile::comfortable_decel,
       0.1,
       1.5,
       "m/s^2",
       {"seed003_table4", "seed004_table2"},
       "deceleration of the walking-speed law (trials/speed_law.h); range: below deliberate "
       "pedestrian stops (0.4, Goldhammer et al. 2014) to fast stops in 2-3 steps (~1); set by "
       "seed 003's cane speed, one value for every profile: seed 004's walker and cane cells "
       "(3:02 empty, 1:53 with obstacles) ask for opposite changes of any speed parameter",
       {"blindfolded_sighted", "blindfolded_walker_user", "novice_vi_user", "sighted",
        "trained_vi_user", "vi_cane_only"}},
      {"veer",
       &WalkerProfile::veer,
       0.05,
       0.5,
       "m/sqrt(s)",
       {"seed004_table2"},
       "veering drift (trials/walker_profile.h): the lateral sd after T s of walking tends to "
       "veer * sqrt(T - veer_time); range around Guth & LaDuke 1994's 0.5-1 m over 20 m, whose "
       "middle the profiles' 0.15 is",
       {"blindfolded_sighted", "blindfolded_walker_user", "novice_vi_user", "trained_vi_user",
        "vi_cane_only"}},
  };
  return registry;
}

std::vector<std::string> FreeParameterKeys() {
  std::vector<std::string> keys;
  for (const auto& p : FreeParameters()) keys.push_back(p.key);
  return keys;
}

const FreeParameter& FindFreeParameter(const std::string& key, const std::string& where) {
  for (const auto& p : FreeParameters())
    if (p.key == key) return p;
  ThrowInputError(where, 0, key,
                  "is not a free parameter of the walker model (free: " +
                      JoinNames(FreeParameterKeys()) + "; the others are sourced)");
}

void CheckProfileValues(const ProfileValues& values, const std::string& where) {
  for (const auto& [key, v] : values) {
    const FreeParameter& p = FindFreeParameter(key, where);
    if (!(v >= p.lo && v <= p.hi))
      ThrowInputError(where, 0, key,
                      FormatValue(v) + " is outside its range (allowed " + FormatValue(p.lo) +
                          ".." + FormatValue(p.hi) + " " + p.unit + ")");
  }
}

void ApplyProfileValues(const ProfileValues& values, WalkerProfile* profile,
                        const std::string& where) {
  CheckProfileValues(values, where);
  for (const auto& [key, v] : values) {
    const FreeParameter& p = FindFreeParameter(key, where);
    if (std::find(p.profiles.begin(), p.profiles.end(), profile->name) != p.profiles.end())
      profile->*p.member = v;
  }
  try {
    profile->Validate();
  } catch (const std::invalid_argument& e) {
    ThrowInputError(where, 0, profile->name, e.what());
  }
}

}  // namespace etasim
