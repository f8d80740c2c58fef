#include "analytic/ground.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "vde/errors.hpp"

namespace vde::analytic {

Ground::Ground(const WorldSettings& world) : world_(world), surfaces_(world) {
    if (world.kind != TerrainKind::flat_plane) grid_.emplace(core::HeightGrid::from_world(world));
}

namespace {
// A NaN position means the model has already blown up; say so where it is first seen.
void check_point(double x, double y) {
    if (std::isnan(x) || std::isnan(y)) throw SimulationError("analytic ground: queried at a NaN position");
}
} // namespace

double Ground::height(double x, double y) const {
    check_point(x, y);
    if (!grid_) return world_.base_height_m + world_.slope_grade * x;
    return grid_->height(x, y);
}

Vec3 Ground::normal(double x, double y) const {
    check_point(x, y);
    if (!grid_) {
        const double s = 1.0 / std::sqrt(1.0 + world_.slope_grade * world_.slope_grade);
        return {-world_.slope_grade * s, 0.0, s};
    }
    return grid_->normal(x, y);
}

} // namespace vde::analytic
