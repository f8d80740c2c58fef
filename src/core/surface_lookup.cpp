#include "core/surface_lookup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vde/errors.hpp"

namespace vde::core {

SurfaceLookup::SurfaceLookup(const WorldSettings& world)
    : types_(world.surfaces), base_(world.base_surface), base_grip_(world.friction_scale),
      polygons_(world.surface_polygons), roads_(world.roads) {
    for (const SurfacePolygon& p : polygons_) {
        Box b{p.x_m.empty() ? 0.0 : p.x_m[0], p.y_m.empty() ? 0.0 : p.y_m[0], 0.0, 0.0};
        b.x1 = b.x0;
        b.y1 = b.y0;
        for (std::size_t k = 0; k < p.x_m.size() && k < p.y_m.size(); ++k) {
            b.x0 = std::min(b.x0, p.x_m[k]);
            b.x1 = std::max(b.x1, p.x_m[k]);
            b.y0 = std::min(b.y0, p.y_m[k]);
            b.y1 = std::max(b.y1, p.y_m[k]);
        }
        polygon_boxes_.push_back(b);
    }
    if (!world.surface_map.image.empty()) {
        try {
            map_.emplace(load_surface_map(world.surface_map));
        } catch (const std::runtime_error& e) {
            throw FileError(world.source_path.empty() ? "<code>" : world.source_path, 0, "surface_map.image",
                            "cannot load the surface map '" + world.surface_map.image + "': " + e.what());
        }
        const SurfaceMap& m = world.surface_map;
        map_x0_ = m.centre_x_m - 0.5 * m.size_x_m;
        map_y1_ = m.centre_y_m + 0.5 * m.size_y_m;
        map_dx_ = m.size_x_m / m.width_px;
        map_dy_ = m.size_y_m / m.height_px;
    }
    uniform_ = polygons_.empty() && roads_.empty() && !map_;
}

// Crossing number: a ray to +x crosses the boundary an odd number of times from inside. A point
// exactly on an edge may fall either side, but always the same side.
bool SurfaceLookup::in_polygon(std::size_t k, double x, double y) const {
    const Box& b = polygon_boxes_[k];
    if (x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1) return false;
    const SurfacePolygon& p = polygons_[k];
    bool inside = false;
    const std::size_t n = std::min(p.x_m.size(), p.y_m.size());
    if (n < 3) return false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const double xi = p.x_m[i], yi = p.y_m[i], xj = p.x_m[j], yj = p.y_m[j];
        if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi)) inside = !inside;
    }
    return inside;
}

int SurfaceLookup::surface_at(double x, double y) const {
    if (uniform_ || std::isnan(x) || std::isnan(y)) return base_;
    for (std::size_t k = polygons_.size(); k-- > 0;)
        if (in_polygon(k, x, y)) return polygons_[k].surface;
    if (!roads_.empty()) {
        const RoadNetwork::Hit hit = roads_.covering(x, y);
        if (hit.road >= 0) return roads_.road(hit.road).road().surface;
    }
    if (map_) {
        const double fc = (x - map_x0_) / map_dx_, fr = (map_y1_ - y) / map_dy_;
        if (fc >= 0.0 && fr >= 0.0 && fc < map_->width && fr < map_->height)
            return map_->at(static_cast<int>(fc), static_cast<int>(fr));
    }
    return base_;
}

const SurfaceType* SurfaceLookup::type(int surface) const {
    if (surface < 0 || surface >= static_cast<int>(types_.size())) surface = base_;
    if (surface < 0 || surface >= static_cast<int>(types_.size())) return nullptr;
    return &types_[static_cast<std::size_t>(surface)];
}

double SurfaceLookup::grip_scale(int surface) const {
    const SurfaceType* t = type(surface);
    return t ? t->grip_scale : base_grip_;
}

double SurfaceLookup::rolling_resistance(int surface) const {
    const SurfaceType* t = type(surface);
    return t ? t->rolling_resistance : 0.0;
}

SurfaceClass SurfaceLookup::surface_class(int surface) const {
    const SurfaceType* t = type(surface);
    return t ? t->surface_class : SurfaceClass::asphalt;
}

} // namespace vde::core
