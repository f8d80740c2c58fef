// The world's objects made ready to draw, without touching OpenGL (so it is tested alone):
// static ones merged into one mesh per square chunk of the ground, in world coordinates, so a
// forest of thousands of trees is a few dozen draw calls that can be culled chunk by chunk;
// dynamic props kept one mesh each, in their own frame, to be drawn where the physics has them.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "mesh_data.hpp"
#include "vde/world_settings.hpp"

namespace drive {

struct StaticChunk {
    MeshData mesh;   // world frame, m; its min/max are the chunk's bounds
    MeshData coarse; // the same objects at Detail::coarse, for far away
};

struct PropMesh {
    int object_id = 0; // index into WorldSettings::objects
    MeshData mesh;     // the prop's own frame (object_meshes.hpp)
    float bound_radius_m = 0; // from its frame's origin to its farthest vertex, for culling
};

struct ObjectBatches {
    std::vector<StaticChunk> chunks;
    std::vector<PropMesh> props;
    std::size_t static_triangles = 0;
    std::vector<std::string> warnings; // a mesh object whose file cannot be drawn (it is left out)
};

// Where a static object stands: its frame's origin and orientation as the simulation placed it.
using ObjectPose = std::function<vde::ObjectState(int object_id)>;

// chunk_size_m: the side of a chunk's square, m (64 m: a few hundred trees at forest density).
ObjectBatches build_object_batches(const vde::WorldSettings& world, const ObjectPose& pose,
                                   double chunk_size_m = 64.0);

// The pose vde::Simulation gives an object it has just placed: base centre at (x, y, ground +
// z), turned by yaw about z, at rest.
vde::ObjectState placed_state(const vde::WorldObject& object, double ground_z_m);

// The object frame to world frame transform of a state.
M4 object_transform(const vde::ObjectState& state);

// A mesh object's model: the file (already resolved by load_world) scaled by mesh_scale, the
// same file read once however many objects use it. Throws MeshLoadError.
MeshData object_file_mesh(const std::string& path, double mesh_scale, std::map<std::string, MeshData>& cache);

} // namespace drive
