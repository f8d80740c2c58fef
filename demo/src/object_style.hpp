// How a world object looks: its colours and, for trees, which of the two kinds it is. The
// physics gives only shapes, sizes and a material name, so the rule is simple and stated here,
// where a world author can find it (docs/demo-objects.md repeats it):
//   - A material whose name contains a known word (wood, brick, stone, rock, concrete, metal,
//     steel, plastic, hay, straw, rubber, asphalt, glass) colours boxes, cylinders, spheres,
//     rocks and ramps with that material's colour.
//   - Otherwise the shape decides: a box at least 2.5 m tall and 2.5 m across is a building
//     (cream plaster, terracotta roof), one lower than 0.3 m a kerb (pale concrete), a dynamic box
//     a crate (wood), any other box a wall (grey stone); a dynamic cylinder of radius >= 0.5 m a
//     hay bale (straw), a smaller one a barrel (red), a static one a post (concrete); cones are
//     orange with a white band, rocks grey, ramps asphalt with a yellow lip, spheres pale grey.
//   - Trees keep bark and leaf colours whatever their material; about a third are conifers,
//     chosen by a hash of their position so the same world always shows the same forest.
#pragma once

#include <vector>

#include "gl_math.hpp"
#include "vde/world_objects.hpp"

namespace drive {

struct ObjectColours {
    V3 main;   // linear RGB 0..1: walls, trunk, cone body, rock, barrel, ramp top
    V3 accent; // linear RGB 0..1: roof, crown, cone band, ramp lip (= main where a shape has none)
};

// The colour a material's name gives, if it names one of the known words.
bool material_colour(const std::string& material_name, V3& colour);

ObjectColours object_colours(const vde::WorldObject& object, const std::vector<vde::Material>& materials);

// A box the rule above calls a building gets a roof colour.
bool is_building(const vde::WorldObject& object);

// Deterministic from the tree's position: the same file always gives the same forest.
bool is_conifer(const vde::WorldObject& tree);

} // namespace drive
