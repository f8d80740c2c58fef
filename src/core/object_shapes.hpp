// The solid shapes of world objects without ODE: hull vertices and faces of the convex ones
// (rock, cone, ramp), and the mass properties of a uniform solid. The ODE world builds its
// geoms from these, so what collides is exactly what these say.
#pragma once

#include <array>
#include <vector>

#include "vde/world_objects.hpp"

namespace vde::core {

// A convex polyhedron in the object's frame (origin at the base centre, z up), m.
struct ConvexHull {
    std::vector<Vec3> points;
    std::vector<std::vector<int>> faces; // vertex indices, counter-clockwise seen from outside
};

// Rock: the regular icosahedron scaled so its extents are size_x × size_y × size_z, base at z = 0.
ConvexHull rock_hull(const WorldObject& o);
// Cone: a 12-sided pyramid of base radius radius_m and height height_m, base at z = 0.
ConvexHull cone_hull(const WorldObject& o);
// Ramp: a wedge from x = -size_x/2 (ground level) rising to size_z at x = +size_x/2 (the lip).
ConvexHull ramp_hull(const WorldObject& o);

// Uniform solid of the object's shape: volume, centre of mass in the object's frame and the
// inertia tensor's diagonal about it in the object's axes (all shapes here are symmetric about
// those axes, so the products of inertia vanish).
struct MassProperties {
    double volume_m3 = 0.0;
    Vec3 centre_m;      // object frame, m
    Vec3 inertia_kgm2;  // about centre_m, object axes, kg·m², for the given mass
};
MassProperties solid_mass_properties(const WorldObject& o, double mass_kg);

// Height of the object's top above its base, m: where a prop's frame origin is taken from.
double object_height(const WorldObject& o);
// Radius of the object's footprint circle about its base centre, m (for keep-out tests).
double footprint_radius(const WorldObject& o);

} // namespace vde::core
