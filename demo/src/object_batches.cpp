#include "object_batches.hpp"

#include <algorithm>
#include <cmath>

#include "mesh_loader.hpp"
#include "object_meshes.hpp"
#include "object_style.hpp"

namespace drive {

vde::ObjectState placed_state(const vde::WorldObject& o, double ground_z_m) {
    vde::ObjectState s;
    s.position_m = {o.x_m, o.y_m, ground_z_m + o.z_m};
    s.orientation = {std::cos(0.5 * o.yaw_rad), 0.0, 0.0, std::sin(0.5 * o.yaw_rad)};
    s.dynamic = o.mass_kg > 0.0;
    return s;
}

M4 object_transform(const vde::ObjectState& s) { return translation(to_v3(s.position_m)) * from_quat(s.orientation); }

MeshData object_file_mesh(const std::string& path, double mesh_scale, std::map<std::string, MeshData>& cache) {
    auto it = cache.find(path);
    if (it == cache.end()) it = cache.emplace(path, load_mesh_file(path)).first;
    MeshData m = it->second;
    const float s = float(mesh_scale);
    for (MeshVertex& v : m.vertices) v.position = s * v.position;
    m.compute_bounds();
    return m;
}

ObjectBatches build_object_batches(const vde::WorldSettings& world, const ObjectPose& pose, double chunk_size_m) {
    ObjectBatches out;
    std::map<std::pair<long, long>, std::size_t> chunk_of; // grid cell -> index in out.chunks
    std::map<std::string, MeshData> files;
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
        const vde::WorldObject& o = world.objects[i];
        const int id = static_cast<int>(i);
        MeshData local, coarse;
        if (o.shape == vde::ObjectShape::mesh) {
            try {
                local = object_file_mesh(o.mesh, o.mesh_scale, files);
            } catch (const MeshLoadError& e) {
                out.warnings.push_back("object " + std::to_string(i) + (o.name.empty() ? "" : " (" + o.name + ")") +
                                       " is not drawn: " + e.what());
                continue;
            }
            coarse = local; // a user's model has one level of detail
        } else {
            const ObjectColours colours = object_colours(o, world.materials);
            local = object_mesh(o, colours);
            if (o.mass_kg <= 0.0) coarse = object_mesh(o, colours, Detail::coarse);
        }
        if (o.mass_kg > 0.0) {
            float r = 0;
            for (const MeshVertex& v : local.vertices) r = std::max(r, length(v.position));
            out.props.push_back({id, std::move(local), r});
            continue;
        }
        const vde::ObjectState s = pose(id);
        const std::pair<long, long> cell{std::lround(std::floor(s.position_m.x / chunk_size_m)),
                                         std::lround(std::floor(s.position_m.y / chunk_size_m))};
        auto [at, fresh] = chunk_of.emplace(cell, out.chunks.size());
        if (fresh) out.chunks.emplace_back();
        append_transformed(out.chunks[at->second].mesh, local, object_transform(s));
        append_transformed(out.chunks[at->second].coarse, coarse, object_transform(s));
        out.static_triangles += local.indices.size() / 3;
    }
    for (StaticChunk& c : out.chunks) {
        c.mesh.compute_bounds();
        c.coarse.compute_bounds();
    }
    return out;
}

} // namespace drive
