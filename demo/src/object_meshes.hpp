// Low-poly meshes of the world's objects, built in code. Each is in the object's own frame, the
// one vde::ObjectState reports: origin at the base centre, +x along the object's yaw, z up, m.
// Where the physics has a hull (the rock's scaled icosahedron, the cone's 12 sides, the ramp's
// wedge) the mesh is that hull exactly, so what a car hits is what the driver sees.
#pragma once

#include "gl_math.hpp"
#include "mesh_data.hpp"
#include "object_style.hpp"
#include "vde/world_objects.hpp"

namespace drive {

inline constexpr int cone_segments = 12;     // the physics' cone hull has 12 sides
inline constexpr int cylinder_segments = 16; // barrels, bales, posts
inline constexpr int trunk_segments = 7;     // thin, seen from afar: few sides
inline constexpr int crown_subdivisions = 1; // icosphere: 80 triangles
inline constexpr int sphere_subdivisions = 2; // icosphere: 320 triangles

// How finely a static object is built: near ones as above; far ones (a chunk beyond
// ObjectRenderer::coarse_distance_m) with a quarter of the crown's triangles and fewer sides,
// which at that distance cover the same pixels. Props and cones are always fine.
enum class Detail { fine, coarse };

// A frustum from radius r0 at z0 to r1 at z1 (r1 = 0: a cone) about the z axis, smooth sides;
// caps where asked and the radius is not zero.
void add_frustum(MeshData& m, float r0, float r1, float z0, float z1, int segments, V3 colour, bool bottom_cap,
                 bool top_cap);
// A sphere of unit icosahedron subdivided `subdivisions` times: 20 · 4^s triangles.
void add_icosphere(MeshData& m, float radius, V3 centre, int subdivisions, V3 colour);

// The regular icosahedron with vertices (0, ±1, ±φ), (±1, ±φ, 0), (±φ, 0, ±1), stretched so its
// extents are exactly size_x × size_y × size_z and standing on z = 0: the rock's physics hull.
MeshData rock_mesh(double size_x_m, double size_y_m, double size_z_m, V3 colour);
// A wedge size_x long (x from -size_x/2 to +size_x/2), size_y wide, rising along +x from the
// ground to size_z at the lip (x = +size_x/2); the last stretch of the slope and the lip face in
// the accent colour, so a driver sees where it ends.
MeshData ramp_mesh(double size_x_m, double size_y_m, double size_z_m, V3 colour, V3 lip_colour);
// A box on the ground (x, y centred, z from 0), its top face in the roof colour.
MeshData box_object_mesh(double size_x_m, double size_y_m, double size_z_m, V3 colour, V3 roof_colour);
// A 12-sided cone, radius at the base, with a band of the accent colour round its middle.
MeshData cone_object_mesh(double radius_m, double height_m, V3 colour, V3 band_colour);
// A brown trunk tapering to 70 % of its radius at height_m with a crown: a sphere centred at the
// trunk's top (crown_centre_z), or, for a conifer, two stacked cones inside that sphere's span.
MeshData tree_mesh(double trunk_radius_m, double trunk_height_m, double crown_radius_m, bool conifer, V3 bark,
                   V3 leaves, Detail detail = Detail::fine);
double crown_centre_z(double trunk_height_m, double crown_radius_m);

// Any built-in shape (not ObjectShape::mesh, which comes from a file), in its style's colours.
MeshData object_mesh(const vde::WorldObject& object, const ObjectColours& colours, Detail detail = Detail::fine);

// Appends `from` moved by a rigid transform (rotation and translation): batches static objects.
void append_transformed(MeshData& to, const MeshData& from, const M4& transform);

// The object's placement as a rigid transform: base centre at (x, y, ground + z), turned by yaw.
M4 placement_transform(const vde::WorldObject& object, double ground_z_m);

} // namespace drive
