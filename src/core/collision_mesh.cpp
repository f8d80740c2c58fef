#include "core/collision_mesh.hpp"

#include <algorithm>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace vde::core {

namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale, TriangleMesh& out) {
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
        const auto base = static_cast<std::uint32_t>(out.vertices.size() / 3);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = transform * mesh.mVertices[v];
            out.vertices.insert(out.vertices.end(), {scale * p.x, scale * p.y, scale * p.z});
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue; // points and lines left after triangulation
            for (unsigned i = 0; i < 3; ++i) out.indices.push_back(base + face.mIndices[i]);
            if (out.indices.size() / 3 > max_mesh_triangles)
                throw std::runtime_error("more than " + std::to_string(max_mesh_triangles) + " triangles");
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, scale, out);
}

} // namespace

TriangleMesh load_collision_mesh(const std::string& path, double metres_per_unit) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode) throw std::runtime_error(importer.GetErrorString());
    TriangleMesh m;
    collect(*scene, *scene->mRootNode, aiMatrix4x4{}, metres_per_unit, m);
    if (m.indices.empty()) throw std::runtime_error("it has no triangles");
    m.min_z_m = m.vertices[2];
    for (std::size_t i = 2; i < m.vertices.size(); i += 3) m.min_z_m = std::min(m.min_z_m, m.vertices[i]);
    return m;
}

} // namespace vde::core
