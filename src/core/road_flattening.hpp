// Roads pressed into a height grid before the trimesh is built (so ODE, the analytic ground and
// the demo's mesh all see the same road). Each road's height along its length is the terrain's
// height under its centre line, averaged over the road's height_smoothing_m; across the paved
// width, and one grid cell's diagonal beyond each edge (so that every triangle with a point on the
// pavement lies wholly at the road's height, whatever the grid's spacing), the ground is set to
// that height, and over the shoulder after that it blends back to the untouched terrain with a
// smoothstep 3t² − 2t³ (no kink at either edge). Beyond nothing changes. Later roads are pressed
// over earlier ones.
#pragma once

#include <vector>

#include "core/height_grid.hpp"
#include "core/road_network.hpp"

namespace vde::core {

// The centre-line heights of one road over a terrain (one per sample, m): the terrain under each
// sample, averaged over the samples within height_smoothing_m / 2 along the road (wrapping on a
// loop). Deterministic; no allocation beyond the result.
std::vector<double> road_centre_heights(const RoadSpline& road, const HeightGrid& terrain);

// Sets every road's heights from the terrain as it was before any road (road_centre_heights),
// then presses the roads into the grid's vertices. The network must have been built with
// extra_reach_m at least the grid's cell diagonal (std::invalid_argument otherwise).
void flatten_roads(HeightGrid& grid, RoadNetwork& roads);

} // namespace vde::core
