// The terrain as the analytic model sees it: the same surface the ODE car drives on. A plane is
// z = base + grade·x; the trimesh kinds use core::HeightGrid, the very triangles ODE collides with.
#pragma once

#include <optional>

#include "core/height_grid.hpp"
#include "core/surface_lookup.hpp"
#include "vde/world_settings.hpp"

namespace vde::analytic {

class Ground {
public:
    // Throws vde::FileError for a heightmap or surface map that cannot be loaded (as the ODE terrain does).
    explicit Ground(const WorldSettings& world);
    double height(double x, double y) const; // m
    Vec3 normal(double x, double y) const;   // upward unit normal
    const core::SurfaceLookup& surfaces() const { return surfaces_; }

private:
    WorldSettings world_;
    std::optional<core::HeightGrid> grid_; // trimesh kinds only
    core::SurfaceLookup surfaces_;
};

} // namespace vde::analytic
