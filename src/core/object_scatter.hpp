// Objects spread over a region by density with a seed (WorldSettings' [[scatter]]): the same
// settings give the same objects on every machine, because the draws come from our own
// generator, not from <random>'s distributions, whose algorithms the standard leaves open.
#pragma once

#include <functional>
#include <vector>

#include "vde/world_objects.hpp"

namespace vde::core {

// Whether an object of footprint radius r (m) may not stand at (x, y) (a road is there).
using PlacementBlocked = std::function<bool(double x_m, double y_m, double radius_m)>;

// count = round(density × area) candidate places; those within keep_out_m (plus the object's
// footprint) of the start point (0, 0), or blocked, are dropped rather than redrawn, so one
// road does not shift every other object.
std::vector<WorldObject> scatter_objects(const ObjectScatter& s, const PlacementBlocked& blocked = {});

// Candidate count of a scatter, before any is dropped: for the loader's size bound.
long long scatter_candidates(const ObjectScatter& s);

} // namespace vde::core
