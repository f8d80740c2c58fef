// Things standing in a world besides its terrain: static obstacles (trees, rocks, buildings,
// walls, kerbs, ramps, meshes) and dynamic props (cones, barrels, crates, bales), each with a
// material. Settings only; vde::Simulation builds them (docs/world-format.md, "Objects").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vde/vehicle_state.hpp"

namespace vde {

// What a surface is made of, for contacts between rigid things (bodywork, objects, the ground
// under a sliding car body). Tyres do not use it: their grip comes from the tyre model and the
// surface type under the wheel.
//
// Two materials in contact combine as
//   friction    mu = mu_a * mu_b           (as Bullet does: a material of friction 1 leaves the
//                                           other's unchanged, so the ground, friction 1, gives a
//                                           car body its own body_friction)
//   restitution e  = max(e_a, e_b)         (as Box2D does: a bouncy ball bounces off anything)
struct Material {
    std::string name;
    double friction = 0.0;    // Coulomb coefficient against a friction-1 surface, dimensionless, [0, 2]
    double restitution = 0.0; // ratio of separating to approaching normal speed, dimensionless, [0, 1]
};

enum class ObjectShape {
    box,      // size_x_m × size_y_m × size_z_m, base on the ground: buildings, walls, kerbs, crates
    cylinder, // upright, radius_m and height_m: posts, barrels, hay bales, tree trunks without a crown
    sphere,   // radius_m, resting on the ground
    cone,     // upright, radius_m at the base, height_m, a 12-sided convex hull: traffic cones
    tree,     // a trunk (radius_m, height_m) carrying a spherical crown (crown_radius_m) on its top
    rock,     // a convex hull: an icosahedron scaled to size_x_m × size_y_m × size_z_m
    ramp,     // a wedge size_x_m long, size_y_m wide, rising along its +x to size_z_m at the lip;
              // tyres drive on it (its top is a road surface), bodywork hits it
    mesh,     // any OBJ, glTF or FBX through assimp, static, as a triangle mesh
};

struct WorldObject {
    std::string name;            // optional label for events and the demo ("" for scattered ones)
    ObjectShape shape = ObjectShape::box;
    double x_m = 0.0, y_m = 0.0; // base centre, world frame, m
    double z_m = 0.0;            // base height above the terrain under (x, y), m (0: standing on it)
    double yaw_rad = 0.0;        // heading of the object's +x about world z, rad
    double size_x_m = 0.0, size_y_m = 0.0, size_z_m = 0.0; // box, rock, ramp, m
    double radius_m = 0.0;       // cylinder, sphere, cone, tree trunk, m
    double height_m = 0.0;       // cylinder, cone, tree trunk, m
    double crown_radius_m = 0.0; // tree, m
    std::string mesh;            // mesh: file path (resolved like a heightmap's, usable from the CWD)
    double mesh_scale = 1.0;     // mesh: metres per model unit
    int material = 0;            // index into WorldSettings::materials
    int surface = -1;            // ramp: the surface type its top gives the tyres, an index into
                                 // WorldSettings::surfaces (-1: the world's base surface)
    // 0: static (fixed in the world). Above 0: a dynamic prop of uniform density (box, cylinder,
    // sphere, cone only), pushed and knocked over by cars; it falls asleep once it has settled.
    double mass_kg = 0.0;
};

// Objects spread over a rectangle by density with a seed: the same file gives the same objects
// everywhere. Never within keep_out_m of the start point (world (0, 0)), nor on a road.
struct ObjectScatter {
    WorldObject prototype;       // shape, sizes and material; position and yaw are drawn
    double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0; // region, world frame, m
    double density_per_ha = 0.0; // objects per hectare (10,000 m²)
    double size_jitter = 0.0;    // each size is scaled by a factor drawn from [1 - j, 1 + j], dimensionless
    double keep_out_m = 0.0;     // clear radius around the start point, m
    std::uint32_t seed = 1;
};

// What the simulation reports about one object after a step (static ones never change).
// The object's frame has its origin at the base centre and its x along yaw_rad when placed.
struct ObjectState {
    Vec3 position_m;     // origin of the object's frame, world frame, m
    Quat orientation;    // object frame to world frame
    Vec3 velocity_m_s;   // of its centre of mass, world frame, m/s
    bool dynamic = false;
    bool asleep = false; // a dynamic prop that has come to rest and left the solver
};

} // namespace vde
