#include "object_meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "primitive_meshes.hpp"

namespace drive {

namespace {

constexpr float golden = 1.6180339887498949f; // φ, the icosahedron's vertex coordinate

constexpr std::array<V3, 12> icosahedron_vertices{{{-1, golden, 0}, {1, golden, 0}, {-1, -golden, 0},
                                                   {1, -golden, 0}, {0, -1, golden}, {0, 1, golden},
                                                   {0, -1, -golden}, {0, 1, -golden}, {golden, 0, -1},
                                                   {golden, 0, 1}, {-golden, 0, -1}, {-golden, 0, 1}}};
constexpr std::array<std::array<std::uint32_t, 3>, 20> icosahedron_faces{{
    {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
    {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1},
}};

// A flat-shaded triangle, wound so its normal points away from `inside`.
void add_flat_triangle(MeshData& m, V3 a, V3 b, V3 c, V3 colour, V3 inside) {
    V3 n = normalize(cross(b - a, c - a));
    if (dot(n, (1.0f / 3.0f) * (a + b + c) - inside) < 0) {
        std::swap(b, c);
        n = -1.0f * n;
    }
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (V3 p : {a, b, c}) m.vertices.push_back({p, n, colour});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

void add_flat_quad(MeshData& m, V3 a, V3 b, V3 c, V3 d, V3 colour, V3 inside) {
    add_flat_triangle(m, a, b, c, colour, inside);
    add_flat_triangle(m, a, c, d, colour, inside);
}

} // namespace

void add_frustum(MeshData& m, float r0, float r1, float z0, float z1, int segments, V3 colour, bool bottom_cap,
                 bool top_cap) {
    // The side's normal leans up by the taper: for a cone, the slope of its surface.
    const float slope = (r0 - r1) / std::max(z1 - z0, 1e-6f);
    const auto ring0 = static_cast<std::uint32_t>(m.vertices.size());
    for (int s = 0; s <= segments; ++s) {
        const float a = float(2 * std::numbers::pi * s / segments), c = std::cos(a), sn = std::sin(a);
        const V3 n = normalize(V3{c, sn, slope});
        m.vertices.push_back({{r0 * c, r0 * sn, z0}, n, colour});
        m.vertices.push_back({{r1 * c, r1 * sn, z1}, n, colour});
    }
    for (int s = 0; s < segments; ++s) {
        const std::uint32_t i = ring0 + static_cast<std::uint32_t>(2 * s);
        m.indices.insert(m.indices.end(), {i, i + 2, i + 3});
        if (r1 > 0) m.indices.insert(m.indices.end(), {i, i + 3, i + 1});
    }
    auto cap = [&](float r, float z, float nz) {
        if (r <= 0) return;
        const auto centre = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.push_back({{0, 0, z}, {0, 0, nz}, colour});
        for (int s = 0; s < segments; ++s) {
            const float a = float(2 * std::numbers::pi * s / segments);
            m.vertices.push_back({{r * std::cos(a), r * std::sin(a), z}, {0, 0, nz}, colour});
        }
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s),
                                b = centre + 1 + static_cast<std::uint32_t>((s + 1) % segments);
            if (nz > 0) m.indices.insert(m.indices.end(), {centre, a, b});
            else m.indices.insert(m.indices.end(), {centre, b, a});
        }
    };
    if (bottom_cap) cap(r0, z0, -1.0f);
    if (top_cap) cap(r1, z1, 1.0f);
}

void add_icosphere(MeshData& m, float radius, V3 centre, int subdivisions, V3 colour) {
    std::vector<V3> points;
    for (V3 v : icosahedron_vertices) points.push_back(normalize(v));
    std::vector<std::array<std::uint32_t, 3>> faces(icosahedron_faces.begin(), icosahedron_faces.end());
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
        auto mid = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = middle.find(key);
            if (it != middle.end()) return it->second;
            points.push_back(normalize(0.5f * (points[a] + points[b])));
            const auto index = static_cast<std::uint32_t>(points.size() - 1);
            middle.emplace(key, index);
            return index;
        };
        std::vector<std::array<std::uint32_t, 3>> finer;
        for (const auto& f : faces) {
            const std::uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (V3 p : points) m.vertices.push_back({centre + radius * p, p, colour});
    for (const auto& f : faces) m.indices.insert(m.indices.end(), {base + f[0], base + f[1], base + f[2]});
}

MeshData rock_mesh(double sx, double sy, double sz, V3 colour) {
    MeshData m;
    const V3 scale{float(sx) / (2 * golden), float(sy) / (2 * golden), float(sz) / (2 * golden)};
    auto at = [&](std::uint32_t i) {
        const V3 v = icosahedron_vertices[i];
        return V3{v.x * scale.x, v.y * scale.y, v.z * scale.z + 0.5f * float(sz)};
    };
    const V3 inside{0, 0, 0.5f * float(sz)};
    for (const auto& f : icosahedron_faces) add_flat_triangle(m, at(f[0]), at(f[1]), at(f[2]), colour, inside);
    m.compute_bounds();
    return m;
}

MeshData ramp_mesh(double sx, double sy, double sz, V3 colour, V3 lip_colour) {
    MeshData m;
    const float a = 0.5f * float(sx), b = 0.5f * float(sy), h = float(sz);
    // The yellow stretch: the last 8 % of the slope, at least 0.25 m where the ramp is long enough.
    const float stripe = std::min(std::max(0.08f * float(sx), 0.25f), 0.5f * float(sx));
    const float xs = a - stripe, zs = h * (xs + a) / float(sx);
    const V3 inside{a - 0.3f * float(sx), 0, 0.25f * h};
    add_flat_quad(m, {-a, -b, 0}, {a, -b, 0}, {a, b, 0}, {-a, b, 0}, colour, inside);         // underside
    add_flat_quad(m, {-a, -b, 0}, {xs, -b, zs}, {xs, b, zs}, {-a, b, 0}, colour, inside);    // slope
    add_flat_quad(m, {xs, -b, zs}, {a, -b, h}, {a, b, h}, {xs, b, zs}, lip_colour, inside);  // its end
    add_flat_quad(m, {a, -b, 0}, {a, -b, h}, {a, b, h}, {a, b, 0}, lip_colour, inside);      // the lip
    for (float y : {-b, b}) add_flat_triangle(m, {-a, y, 0}, {a, y, 0}, {a, y, h}, colour, inside); // sides
    m.compute_bounds();
    return m;
}

MeshData box_object_mesh(double sx, double sy, double sz, V3 colour, V3 roof_colour) {
    const float a = 0.5f * float(sx), b = 0.5f * float(sy);
    MeshData m = box_mesh({-a, -b, 0}, {a, b, float(sz)}, colour);
    // box_mesh writes the top face second: its four vertices, after the bottom's four.
    for (std::size_t v = 4; v < 8; ++v) m.vertices[v].colour = roof_colour;
    return m;
}

MeshData cone_object_mesh(double radius, double height, V3 colour, V3 band_colour) {
    MeshData m;
    const float r = float(radius), h = float(height);
    auto radius_at = [&](float z) { return r * (1.0f - z / h); };
    // A reflective collar a fifth of the height, as on road cones.
    const float z1 = 0.40f * h, z2 = 0.60f * h;
    add_frustum(m, r, radius_at(z1), 0, z1, cone_segments, colour, true, false);
    add_frustum(m, radius_at(z1), radius_at(z2), z1, z2, cone_segments, band_colour, false, false);
    add_frustum(m, radius_at(z2), 0, z2, h, cone_segments, colour, false, false);
    m.compute_bounds();
    return m;
}

double crown_centre_z(double trunk_height_m, double /*crown_radius_m*/) { return trunk_height_m; }

MeshData tree_mesh(double trunk_radius, double trunk_height, double crown_radius, bool conifer, V3 bark, V3 leaves,
                   Detail detail) {
    MeshData m;
    const bool fine = detail == Detail::fine;
    const float r = float(trunk_radius), h = float(trunk_height), c = float(crown_radius);
    add_frustum(m, r, 0.7f * r, 0, h, fine ? trunk_segments : 4, bark, false, false);
    const float zc = float(crown_centre_z(trunk_height, crown_radius));
    if (conifer) {
        const int sides = fine ? 10 : 6;
        add_frustum(m, c, 0, zc - 0.8f * c, zc + 0.45f * c, sides, leaves, true, false);
        add_frustum(m, 0.72f * c, 0, zc - 0.1f * c, zc + c, sides, leaves, true, false);
    } else {
        add_icosphere(m, c, {0, 0, zc}, fine ? crown_subdivisions : 0, leaves);
    }
    m.compute_bounds();
    return m;
}

MeshData object_mesh(const vde::WorldObject& o, const ObjectColours& c, Detail detail) {
    using vde::ObjectShape;
    const bool fine = detail == Detail::fine;
    MeshData m;
    switch (o.shape) {
    case ObjectShape::box: return box_object_mesh(o.size_x_m, o.size_y_m, o.size_z_m, c.main, c.accent);
    case ObjectShape::rock: return rock_mesh(o.size_x_m, o.size_y_m, o.size_z_m, c.main);
    case ObjectShape::ramp: return ramp_mesh(o.size_x_m, o.size_y_m, o.size_z_m, c.main, c.accent);
    case ObjectShape::cone: return cone_object_mesh(o.radius_m, o.height_m, c.main, c.accent);
    case ObjectShape::tree:
        return tree_mesh(o.radius_m, o.height_m, o.crown_radius_m, is_conifer(o), c.main, c.accent, detail);
    case ObjectShape::cylinder:
        add_frustum(m, float(o.radius_m), float(o.radius_m), 0, float(o.height_m), fine ? cylinder_segments : 8, c.main,
                    true, true);
        break;
    case ObjectShape::sphere:
        add_icosphere(m, float(o.radius_m), {0, 0, float(o.radius_m)}, fine ? sphere_subdivisions : 1, c.main);
        break;
    case ObjectShape::mesh: break; // from its file (object_renderer.cpp)
    }
    m.compute_bounds();
    return m;
}

void append_transformed(MeshData& to, const MeshData& from, const M4& t) {
    const auto base = static_cast<std::uint32_t>(to.vertices.size());
    to.vertices.reserve(to.vertices.size() + from.vertices.size());
    for (const MeshVertex& v : from.vertices)
        to.vertices.push_back({transform_point(t, v.position), transform_direction(t, v.normal), v.colour});
    to.indices.reserve(to.indices.size() + from.indices.size());
    for (std::uint32_t i : from.indices) to.indices.push_back(base + i);
}

M4 placement_transform(const vde::WorldObject& o, double ground_z_m) {
    return translation({float(o.x_m), float(o.y_m), float(ground_z_m + o.z_m)}) * rotation_z(float(o.yaw_rad));
}

} // namespace drive
