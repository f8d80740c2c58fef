// The ground as ODE sees it: a plane, or a trimesh built from a height grid.
#pragma once

#include <memory>
#include <ode/ode.h>

#include "core/surface_lookup.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/world_settings.hpp"

namespace vde::ode {

class Terrain {
public:
    // Throws vde::FileError for a missing or unreadable heightmap or surface map.
    Terrain(const WorldSettings& world, dSpaceID space);
    ~Terrain();
    Terrain(const Terrain&) = delete;
    Terrain& operator=(const Terrain&) = delete;

    dGeomID geom() const;
    bool is_trimesh() const;
    // Upward unit normal of a trimesh triangle: the `side1` index of a contact with geom().
    Vec3 face_normal(int triangle) const;
    // Height of the triangulated surface below (x, y), and its upward unit normal. Outside the
    // terrain, the nearest edge's value.
    double height(double x, double y) const;
    Vec3 normal(double x, double y) const;
    // The surface types laid over the ground (and their grip for an object's surface index).
    const core::SurfaceLookup& surfaces() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace vde::ode
