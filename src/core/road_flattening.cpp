#include "core/road_flattening.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vde::core {

std::vector<double> road_centre_heights(const RoadSpline& road, const HeightGrid& terrain) {
    const auto& s = road.samples();
    const std::size_t m = s.size();
    std::vector<double> raw(m), out(m);
    for (std::size_t k = 0; k < m; ++k) raw[k] = terrain.height(s[k].x_m, s[k].y_m);
    if (m < 2) return raw;
    const double step = road.length_m() / static_cast<double>(road.closed() ? m : m - 1);
    // Samples on each side inside half the averaging length (0: none, the raw heights).
    const double half = 0.5 * road.road().height_smoothing_m;
    const std::size_t reach = std::min(m - 1, static_cast<std::size_t>(std::floor(half / step + 1e-9)));
    for (std::size_t k = 0; k < m; ++k) {
        double sum = 0.0;
        int count = 0;
        for (std::size_t d = 0; d <= 2 * reach; ++d) {
            const long j = static_cast<long>(k) + static_cast<long>(d) - static_cast<long>(reach);
            long idx = j;
            if (road.closed()) idx = ((j % static_cast<long>(m)) + static_cast<long>(m)) % static_cast<long>(m);
            else if (j < 0 || j >= static_cast<long>(m)) continue; // an open road's ends average what there is
            sum += raw[static_cast<std::size_t>(idx)];
            ++count;
        }
        out[k] = sum / count;
    }
    return out;
}

void flatten_roads(HeightGrid& grid, RoadNetwork& roads) {
    if (roads.empty()) return;
    const double pad = std::hypot(grid.dx(), grid.dy());
    if (roads.extra_reach_m() < pad)
        throw std::invalid_argument("flatten_roads: the RoadNetwork's extra_reach_m must be at least the grid's cell diagonal");
    // Every road's heights come from the untouched terrain, before any is pressed in.
    for (int r = 0; r < roads.size(); ++r) roads.road(r).set_heights(road_centre_heights(roads.road(r), grid));
    for (int r = 0; r < roads.size(); ++r) {
        const Road& road = roads.road(r).road();
        // Level out to one cell diagonal past the paved edge, so that every triangle with a point
        // on the pavement has all three corners at the road's height.
        const double half = 0.5 * road.width_m + pad;
        for (int k = 0; k < grid.ny(); ++k)
            for (int i = 0; i < grid.nx(); ++i) {
                const CentreLinePoint p = roads.near_road(r, grid.vertex_x(i), grid.vertex_y(k));
                if (!std::isfinite(p.distance_m)) continue;
                const double z = grid.vertex_height(i, k);
                if (p.distance_m <= half) {
                    grid.set_vertex_height(i, k, p.height_m);
                } else if (road.shoulder_m > 0.0 && p.distance_m < half + road.shoulder_m) {
                    const double t = (p.distance_m - half) / road.shoulder_m; // 0 at the edge, 1 outside
                    const double w = t * t * (3.0 - 2.0 * t);
                    grid.set_vertex_height(i, k, p.height_m + w * (z - p.height_m));
                }
            }
    }
}

} // namespace vde::core
