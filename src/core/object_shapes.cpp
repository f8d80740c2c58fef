#include "core/object_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vde::core {

namespace {

ConvexHull icosahedron() {
    // 12 vertices (0, ±1, ±φ) and their cyclic permutations; 20 faces.
    const double p = std::numbers::phi;
    ConvexHull h;
    h.points = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    h.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
               {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    return h;
}

} // namespace

ConvexHull rock_hull(const WorldObject& o) {
    ConvexHull h = icosahedron();
    // The icosahedron spans [-φ, φ] on every axis; scale each axis to its size and lift the base.
    const double p = std::numbers::phi;
    for (Vec3& v : h.points) {
        v.x *= 0.5 * o.size_x_m / p;
        v.y *= 0.5 * o.size_y_m / p;
        v.z = (v.z / p + 1.0) * 0.5 * o.size_z_m;
    }
    return h;
}

ConvexHull cone_hull(const WorldObject& o) {
    constexpr int sides = 12;
    ConvexHull h;
    for (int k = 0; k < sides; ++k) {
        const double a = 2.0 * std::numbers::pi * k / sides;
        h.points.push_back({o.radius_m * std::cos(a), o.radius_m * std::sin(a), 0.0});
    }
    h.points.push_back({0.0, 0.0, o.height_m});
    std::vector<int> base;
    for (int k = sides - 1; k >= 0; --k) base.push_back(k); // seen from below: clockwise from above
    h.faces.push_back(base);
    for (int k = 0; k < sides; ++k) h.faces.push_back({k, (k + 1) % sides, sides});
    return h;
}

ConvexHull ramp_hull(const WorldObject& o) {
    const double hx = 0.5 * o.size_x_m, hy = 0.5 * o.size_y_m, z = o.size_z_m;
    ConvexHull h;
    // 0-1 the low edge, 2-3 the bottom of the lip face, 4-5 the lip.
    h.points = {{-hx, -hy, 0}, {-hx, hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {hx, -hy, z}, {hx, hy, z}};
    h.faces = {{0, 1, 3, 2},  // bottom (normal -z)
               {0, 2, 4},     // right side (normal -y)
               {1, 5, 3},     // left side (normal +y)
               {2, 3, 5, 4},  // the lip's vertical face (normal +x)
               {0, 4, 5, 1}}; // the driving surface
    return h;
}

MassProperties solid_mass_properties(const WorldObject& o, double m) {
    MassProperties p;
    switch (o.shape) {
    case ObjectShape::box: {
        const double a = o.size_x_m, b = o.size_y_m, c = o.size_z_m;
        p.volume_m3 = a * b * c;
        p.centre_m = {0, 0, 0.5 * c};
        p.inertia_kgm2 = {m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0, m * (a * a + b * b) / 12.0};
        break;
    }
    case ObjectShape::cylinder: {
        const double r = o.radius_m, h = o.height_m;
        p.volume_m3 = std::numbers::pi * r * r * h;
        p.centre_m = {0, 0, 0.5 * h};
        const double t = m * (3.0 * r * r + h * h) / 12.0;
        p.inertia_kgm2 = {t, t, 0.5 * m * r * r};
        break;
    }
    case ObjectShape::sphere: {
        const double r = o.radius_m;
        p.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        p.centre_m = {0, 0, r};
        const double i = 0.4 * m * r * r;
        p.inertia_kgm2 = {i, i, i};
        break;
    }
    case ObjectShape::cone: {
        // A solid right circular cone: centroid a quarter of the height up; I_z = 3/10 m r²,
        // I_x = I_y = 3/20 m r² + 3/80 m h² about the centroid.
        const double r = o.radius_m, h = o.height_m;
        p.volume_m3 = std::numbers::pi * r * r * h / 3.0;
        p.centre_m = {0, 0, 0.25 * h};
        const double t = m * (3.0 * r * r / 20.0 + 3.0 * h * h / 80.0);
        p.inertia_kgm2 = {t, t, 0.3 * m * r * r};
        break;
    }
    default: break; // static-only shapes have no mass
    }
    return p;
}

double object_height(const WorldObject& o) {
    switch (o.shape) {
    case ObjectShape::box:
    case ObjectShape::rock:
    case ObjectShape::ramp: return o.size_z_m;
    case ObjectShape::cylinder:
    case ObjectShape::cone: return o.height_m;
    case ObjectShape::sphere: return 2.0 * o.radius_m;
    case ObjectShape::tree: return o.height_m + o.crown_radius_m;
    case ObjectShape::mesh: return 0.0;
    }
    return 0.0;
}

double footprint_radius(const WorldObject& o) {
    switch (o.shape) {
    case ObjectShape::box:
    case ObjectShape::rock:
    case ObjectShape::ramp: return 0.5 * std::hypot(o.size_x_m, o.size_y_m);
    case ObjectShape::cylinder:
    case ObjectShape::cone:
    case ObjectShape::sphere: return o.radius_m;
    case ObjectShape::tree: return std::max(o.radius_m, o.crown_radius_m);
    case ObjectShape::mesh: return 0.0;
    }
    return 0.0;
}

} // namespace vde::core
