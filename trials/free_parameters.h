#pragma once
// The free parameters of the walker model: the profile keys (assets/walkers/*.yaml) whose value
// is fitted on seed results rather than taken from a source (issue 13). Every other profile key
// is sourced or an assumption stated in its file; only the keys listed here are fitted, each on
// the fit set named with it, by `etasim calibrate` (sim/study/calibrate_fit.h), and a calibration
// (a map key -> value, sim/study/calibrate_file.h) overlays them on the profiles that share them.

#include <map>
#include <string>
#include <vector>

#include "trials/walker_profile.h"

namespace etasim {

struct FreeParameter {
  std::string key;  ///< the profile key
  double WalkerProfile::*member;
  double lo, hi;     ///< the search range, in the key's unit
  std::string unit;  ///< SI
  /// The fit sets (sim/study/calibrate_figures.h) the value in the profile files was fitted on.
  std::vector<std::string> fitted_on;
  std::string why;  ///< what it is and where its range comes from
  /// The profiles whose files carry the fitted value (one value shared by all of them).
  std::vector<std::string> profiles;
};

/// The registry, in the order `calibrate` fits them.
const std::vector<FreeParameter>& FreeParameters();
/// The entry of `key`; an InputError naming `where` and the free keys otherwise.
const FreeParameter& FindFreeParameter(const std::string& key, const std::string& where);
std::vector<std::string> FreeParameterKeys();

/// Free parameter values (key -> value): a calibration's overlay on the profiles.
using ProfileValues = std::map<std::string, double>;

/// InputError naming `where` unless every key is a free parameter and its value within range.
void CheckProfileValues(const ProfileValues& values, const std::string& where);

/// Sets each value on `profile` when the profile is one of its parameter's `profiles` (a
/// sighted profile does not veer whatever the calibration says) and validates the result.
/// Keys must be free parameters and values within their range (InputError naming `where`).
void ApplyProfileValues(const ProfileValues& values, WalkerProfile* profile,
                        const std::string& where);

}  // namespace etasim
