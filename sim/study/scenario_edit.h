#pragma once
// Setting one key of a scenario's YAML text by its dotted path (`lighting.sun.irradiance`,
// `world.people.0.speed`: a number indexes a list), for `etasim sweep`. Only the tree is edited
// here: whether the key exists in the scenario format and the value is allowed is the strict
// loader's to say (scenes/scenario_loader.h), so a missing mapping on the way is created and its
// unknown key then refused by the loader, never silently accepted.
//
// A list of entries (`world.people`, `world.obstacles`, `world.stairs`) cannot be set as a
// whole: a sweep sets a key of one entry (`world.people.0.speed`) or a generator's count
// (`world.clutter.people.count`: people standing in the corridor).

#include <string>

#include "sim/study/sweep_grid.h"

namespace etasim {

/// The scenario text with every assignment of `point` applied (in order). InputError
/// ("--param PATH=VALUE: ...") for a value that is not YAML, a path through a value or past the
/// end of a list, and a whole list of entries.
std::string ApplyAssignments(const std::string& yaml_text, const SweepPoint& point);

}  // namespace etasim
