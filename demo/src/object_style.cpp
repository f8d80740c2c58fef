#include "object_style.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace drive {

namespace {

struct NamedColour {
    std::string_view word;
    V3 colour;
};

// First match wins, so "hay" is found before a later, broader word could claim the name.
constexpr std::array<NamedColour, 13> named_colours{{
    {"wood", {0.50f, 0.34f, 0.18f}},     {"brick", {0.58f, 0.26f, 0.18f}},  {"stone", {0.52f, 0.50f, 0.46f}},
    {"rock", {0.47f, 0.46f, 0.44f}},     {"concrete", {0.66f, 0.65f, 0.62f}}, {"metal", {0.55f, 0.57f, 0.60f}},
    {"steel", {0.55f, 0.57f, 0.60f}},    {"plastic", {0.92f, 0.42f, 0.08f}}, {"hay", {0.84f, 0.70f, 0.34f}},
    {"straw", {0.84f, 0.70f, 0.34f}},    {"rubber", {0.10f, 0.10f, 0.10f}}, {"asphalt", {0.28f, 0.28f, 0.30f}},
    {"glass", {0.60f, 0.75f, 0.80f}},
}};

constexpr V3 plaster{0.86f, 0.80f, 0.66f}, terracotta{0.66f, 0.28f, 0.17f}, kerb_concrete{0.74f, 0.73f, 0.70f},
    crate_wood{0.62f, 0.45f, 0.24f}, wall_stone{0.55f, 0.53f, 0.49f}, straw{0.84f, 0.70f, 0.34f},
    barrel_red{0.62f, 0.12f, 0.09f}, post_concrete{0.66f, 0.65f, 0.62f}, cone_orange{1.00f, 0.38f, 0.04f},
    cone_white{0.95f, 0.95f, 0.95f}, rock_grey{0.47f, 0.46f, 0.44f}, ramp_asphalt{0.30f, 0.30f, 0.32f},
    ramp_yellow{0.95f, 0.78f, 0.10f}, sphere_grey{0.75f, 0.75f, 0.73f}, bark{0.36f, 0.24f, 0.13f},
    leaves{0.20f, 0.45f, 0.14f}, needles{0.09f, 0.30f, 0.15f}, mesh_grey{0.7f, 0.7f, 0.7f};

} // namespace

bool material_colour(const std::string& name, V3& colour) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const NamedColour& n : named_colours)
        if (lower.find(n.word) != std::string::npos) {
            colour = n.colour;
            return true;
        }
    return false;
}

bool is_building(const vde::WorldObject& o) {
    return o.shape == vde::ObjectShape::box && o.mass_kg <= 0.0 && o.size_z_m >= 2.5 &&
           std::min(o.size_x_m, o.size_y_m) >= 2.5;
}

bool is_conifer(const vde::WorldObject& tree) {
    // Centimetre grid positions hashed (the same murmur-style mix as the terrain's detail noise).
    const auto ix = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::lround(tree.x_m * 100.0)));
    const auto iy = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::lround(tree.y_m * 100.0)));
    std::uint32_t h = ix * 374761393u + iy * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    h ^= h >> 16;
    return h % 3u == 0u;
}

ObjectColours object_colours(const vde::WorldObject& o, const std::vector<vde::Material>& materials) {
    using vde::ObjectShape;
    V3 named;
    const bool has_named = o.material >= 0 && static_cast<std::size_t>(o.material) < materials.size() &&
                           material_colour(materials[static_cast<std::size_t>(o.material)].name, named);
    auto with_material = [&](V3 fallback) { return has_named ? named : fallback; };
    switch (o.shape) {
    case ObjectShape::tree: return {bark, is_conifer(o) ? needles : leaves};
    case ObjectShape::cone: return {cone_orange, cone_white};
    case ObjectShape::rock: { const V3 c = with_material(rock_grey); return {c, c}; }
    case ObjectShape::ramp: return {with_material(ramp_asphalt), ramp_yellow};
    case ObjectShape::sphere: { const V3 c = with_material(sphere_grey); return {c, c}; }
    case ObjectShape::mesh: return {mesh_grey, mesh_grey};
    case ObjectShape::cylinder: {
        const V3 fallback = o.mass_kg <= 0.0 ? post_concrete : o.radius_m >= 0.5 ? straw : barrel_red;
        const V3 c = with_material(fallback);
        return {c, c};
    }
    case ObjectShape::box: break;
    }
    if (is_building(o)) return {with_material(plaster), terracotta};
    const V3 fallback = o.size_z_m < 0.3 ? kerb_concrete : o.mass_kg > 0.0 ? crate_wood : wall_stone;
    const V3 c = with_material(fallback);
    return {c, c};
}

} // namespace drive
