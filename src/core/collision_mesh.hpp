// A static collision mesh read from an OBJ, glTF or FBX file through assimp: every triangle of
// every mesh in the file, with the node transforms applied, in the model's own axes (z up, as
// the world's), scaled to metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vde::core {

struct TriangleMesh {
    std::vector<double> vertices;        // x, y, z per vertex, m
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
    double min_z_m = 0.0;                // lowest vertex, m
};

// A mesh file bigger than this is not a prop but a terrain; the world's terrain budget applies.
inline constexpr std::size_t max_mesh_triangles = 1u << 20;

// Throws std::runtime_error saying what is wrong (missing, unreadable, no triangles, too many).
TriangleMesh load_collision_mesh(const std::string& path, double metres_per_unit);

} // namespace vde::core
