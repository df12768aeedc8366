#pragma once
// Pole layout generators: an entry of a scene's "poles" array is either one
// pole or an object with a "generator" key that expands, in place and in a
// fixed order, to many poles. See the README for every generator's fields.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liondance/planner/scene.h"

namespace liondance {

/// Expands one entry of "poles" (a pole or a generator) at `pointer`,
/// appending to `out`. Throws InputError; refuses to grow `out` past kMaxPoles.
void expandPoleEntry(const nlohmann::json& entry, const std::string& file, const std::string& pointer,
                     std::vector<Pole>& out);

/// The standard 21-pole competition array, lion entering along +y from the
/// origin: heights 1.2–2.5 m, 0.30 m plates, centre gaps 0.39–1.8 m, a gap
/// that only a jump crosses and a 90° right-hand curve. Pole order: rows
/// left (−x) then right (+x); the curve's pairs outer (left) then inner.
std::vector<Pole> competition21Layout();

}  // namespace liondance
