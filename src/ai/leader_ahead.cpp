// The nearest obstacle ahead along a path, within a corridor: what a following driver reacts to.
#include <algorithm>
#include <cmath>

#include "vde/ai.hpp"

namespace vde {

LeaderGap leader_ahead(const DrivePath& path, const PathLocation& self, double self_front_m, double corridor_half_width_m,
                       const std::vector<PathObstacle>& obstacles, double horizon_m) {
    LeaderGap best;
    const PlanePoint here = path.point_at(self.station_m);
    const double spacing = path.length_m() / static_cast<double>(path.samples().size());
    for (const PathObstacle& o : obstacles) {
        const double chord = std::hypot(o.position.x_m - here.x_m, o.position.y_m - here.y_m);
        if (chord > horizon_m + corridor_half_width_m + o.rear_m) continue;
        // The chord is never longer than the arc: search from there forward.
        const std::size_t guess = self.sample + static_cast<std::size_t>(chord / spacing);
        const std::size_t hint = path.closed() ? guess % path.samples().size() : std::min(guess, path.samples().size() - 1);
        const PathLocation at = path.locate(o.position, hint, 30.0);
        double ahead = at.station_m - self.station_m;
        if (path.closed()) ahead = std::remainder(ahead, path.length_m());
        if (ahead <= 0.0 || ahead > horizon_m) continue;
        if (std::abs(at.offset_m) > corridor_half_width_m + o.half_width_m) continue;
        const double gap = ahead - self_front_m - o.rear_m;
        if (!best.found || gap < best.gap_m) {
            best.found = true;
            best.gap_m = gap;
            best.speed_m_s = o.speed_m_s * std::cos(o.heading_rad - at.heading_rad);
        }
    }
    return best;
}

} // namespace vde
