// Roads pressed into a height grid before the trimesh is built (so ODE, the analytic ground and
// the demo's mesh all see the same road). Each road's height along its length is the terrain's
// height under its centre line, averaged over the road's height_smoothing_m; across the paved
// width the ground is set to that height (flat from edge to edge), and over the shoulder it blends
// back to the untouched terrain with a smoothstep 3t² − 2t³ (no kink at either edge). Beyond the
// shoulder nothing changes. Later roads are pressed over earlier ones.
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
// then presses the roads into the grid's vertices.
void flatten_roads(HeightGrid& grid, RoadNetwork& roads);

} // namespace vde::core
