// Which surface type is under a world point, and what it does to a tyre, without ODE. Built once
// per world (it decodes the surface map and samples the roads); each query is then a few
// comparisons: polygons (last first) over roads (last first) over the surface map over the
// world's base surface (vde/surfaces.hpp). Both car models ask it for every wheel every step; the
// ODE world asks grip_scale(object.surface) for a ramp's top.
#pragma once

#include <optional>
#include <vector>

#include "core/road_network.hpp"
#include "core/surface_map.hpp"
#include "vde/world_settings.hpp"

namespace vde::core {

class SurfaceLookup {
public:
    // Throws vde::FileError (key surface_map.image, line 0, the world's source_path) when the
    // surface map cannot be loaded, and std::invalid_argument for roads validate_world refuses.
    explicit SurfaceLookup(const WorldSettings& world);

    // The surface under (x, y): an index into WorldSettings::surfaces, or -1 for the default base
    // surface (a world with no base_surface). A NaN coordinate gives the base surface.
    int surface_at(double x, double y) const;

    // What surface s (an index, or -1) gives a tyre. -1 and any index out of range are the base
    // surface: its type's numbers, or grip friction_scale, rolling resistance 0 and class asphalt.
    double grip_scale(int surface) const;         // multiplies the tyre's friction limits, dimensionless
    double rolling_resistance(int surface) const; // added to the tyre's rolling-resistance coefficient, dimensionless
    SurfaceClass surface_class(int surface) const;

    // True when every point is the base surface (no map, polygons or roads): surface_at is then
    // one comparison.
    bool uniform() const { return uniform_; }
    const RoadNetwork& roads() const { return roads_; }

private:
    const SurfaceType* type(int surface) const;
    bool in_polygon(std::size_t k, double x, double y) const;

    std::vector<SurfaceType> types_;
    int base_ = -1;
    double base_grip_ = 1.0;
    bool uniform_ = true;
    std::vector<SurfacePolygon> polygons_;
    struct Box {
        double x0, y0, x1, y1;
    };
    std::vector<Box> polygon_boxes_;
    RoadNetwork roads_;
    std::optional<SurfaceIndexImage> map_;
    double map_x0_ = 0.0, map_y1_ = 0.0, map_dx_ = 1.0, map_dy_ = 1.0; // west edge, north edge, cell size, m
};

} // namespace vde::core
