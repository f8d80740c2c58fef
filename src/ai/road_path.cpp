// A world road as a DrivePath: the AI drives the centre line the terrain was pressed along.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/height_grid.hpp"
#include "core/road_spline.hpp"
#include "vde/ai.hpp"

namespace vde {

DrivePath road_path(const WorldSettings& world, const std::string& road_name) {
    for (const Road& r : world.roads) {
        if (r.name != road_name) continue;
        const core::RoadSpline spline(r, 2.0);
        std::vector<PlanePoint> points;
        for (const core::CentreLineSample& s : spline.samples()) points.push_back({s.x_m, s.y_m});
        // A closed spline's samples end a spacing short of the start; drop a duplicate if any.
        if (r.closed && points.size() > 2) {
            const PlanePoint& a = points.front();
            const PlanePoint& b = points.back();
            if (a.x_m == b.x_m && a.y_m == b.y_m) points.pop_back();
        }
        DrivePath path(points, r.width_m, r.closed);
        // The heights the road was pressed to: what the speed plan's crests and dips come from.
        std::vector<double> heights;
        heights.reserve(path.samples().size());
        if (world.kind == TerrainKind::flat_plane) {
            for (const PlanePoint& p : path.samples()) heights.push_back(world.base_height_m + world.slope_grade * p.x_m);
        } else {
            const core::HeightGrid grid = core::HeightGrid::from_world(world);
            for (const PlanePoint& p : path.samples()) heights.push_back(grid.height(p.x_m, p.y_m));
        }
        path.set_heights(heights);
        return path;
    }
    std::string names;
    for (const Road& r : world.roads) names += (names.empty() ? "\"" : ", \"") + r.name + "\"";
    throw std::invalid_argument("no road named \"" + road_name + "\" in the world" +
                                (names.empty() ? std::string(" (it has none)") : ": expected one of " + names));
}

} // namespace vde
