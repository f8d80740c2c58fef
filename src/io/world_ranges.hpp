// The accepted range of every number in a world: one table that both the file reader
// (load_world) and the check of settings built in code (validate_world) use.
#pragma once

namespace vde::io::world_range {

struct Range {
    double lo, hi;
    const char* what;
};

// 100 km. OPCODE's trees and ray tests are single precision; at 50 km from the origin a float
// still resolves about 4 mm.
inline constexpr Range size{1.0, 100000.0, "terrain extent, m"};
inline constexpr Range base_height{-10000.0, 10000.0, "height of the ground (black pixel), m"};
// A grade of 10 is 84°: steeper grids make degenerate triangles.
inline constexpr Range slope_grade{-10.0, 10.0, "rise per run along +x, dimensionless"};
inline constexpr Range grid_spacing{0.1, 1000.0, "triangle grid spacing, m"};
inline constexpr Range height_scale{0.0, 10000.0, "height of white above black, m"};
inline constexpr Range gravity{0.1, 100.0, "magnitude of gravity, m/s²"};
inline constexpr Range air_density{0.0, 100.0, "air density, kg/m³"};
inline constexpr Range friction_scale{0.0, 5.0, "grip relative to dry asphalt"};
inline constexpr Range body_friction{0.0, 2.0, "friction coefficient of bodywork sliding on the ground"};

} // namespace vde::io::world_range

namespace vde::io::world_range {

// Objects ([[materials]], [[objects]], [[scatter]]).
inline constexpr Range material_friction{0.0, 2.0, "friction coefficient against a friction-1 surface"};
inline constexpr Range restitution{0.0, 1.0, "coefficient of restitution"};
inline constexpr Range object_place{-100000.0, 100000.0, "an object's position, m"};
inline constexpr Range object_lift{-100.0, 1000.0, "an object's base height above the terrain, m"};
inline constexpr Range object_yaw_deg{-360.0, 360.0, "heading, degrees"};
inline constexpr Range object_size{0.01, 1000.0, "an object's size, m"};
inline constexpr Range object_radius{0.01, 100.0, "a radius, m"};
// A 40 t prop is a bus; a 0.1 kg one is lighter than a cone and makes the contacts stiff.
inline constexpr Range prop_mass{0.1, 40000.0, "a prop's mass, kg"};
inline constexpr Range mesh_scale{1e-4, 1e4, "metres per model unit"};
inline constexpr Range scatter_density{0.0, 10000.0, "objects per hectare"};
inline constexpr Range size_jitter{0.0, 0.9, "relative size spread"};
inline constexpr Range keep_out{0.0, 10000.0, "clear radius around the start point, m"};
// Bounds the memory and the build time of a world (each object is a few geoms).
inline constexpr long long max_objects = 100000;

} // namespace vde::io::world_range
