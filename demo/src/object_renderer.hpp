// Draws the world's objects (object_batches.hpp): the static chunks near enough and in view,
// then each dynamic prop at the pose the physics gives it this frame. Culling is by chunk: a
// chunk wholly outside the view, or farther than draw_distance_m, costs nothing but the test.
#pragma once

#include <vector>

#include "gl_util.hpp"
#include "mesh_renderer.hpp"
#include "object_batches.hpp"

namespace drive {

struct ObjectDrawStats {
    int chunks_drawn = 0, chunks_total = 0;
    int chunks_coarse = 0; // of those drawn
    int props_drawn = 0, props_total = 0;
    std::size_t triangles_drawn = 0; // static and props, this frame
};

class ObjectRenderer {
public:
    // Uploads the batches; needs a current GL context.
    explicit ObjectRenderer(const ObjectBatches& batches);

    // Beyond this, m, objects are not drawn: at the lighting's fog density they are then at most
    // a fifth of their own colour against the haze.
    float draw_distance_m = 800.0f;
    // Chunks farther than this, m, are drawn coarse (object_meshes.hpp, Detail): at 120 m a
    // 5 m crown is some 25 pixels across on a 720-line screen, where 20 faces look like 80.
    float coarse_distance_m = 120.0f;

    // Within mesh_renderer.begin() ... end(). pose(id) is a prop's pose this frame.
    void draw(MeshRenderer& renderer, const M4& view_proj, V3 eye, const ObjectPose& pose);

    const ObjectDrawStats& stats() const { return stats_; } // of the last draw
    bool empty() const { return chunks_.empty() && props_.empty(); }

private:
    struct Chunk {
        GpuMesh mesh, coarse;
        V3 min, max;
        std::size_t triangles = 0, coarse_triangles = 0;
    };
    struct Prop {
        int object_id = 0;
        GpuMesh mesh;
        float bound_radius_m = 0;
        std::size_t triangles = 0;
    };
    std::vector<Chunk> chunks_;
    std::vector<Prop> props_;
    ObjectDrawStats stats_;
};

// Whether a box of the world (min..max) may be seen through view_proj: false only when all its
// corners are beyond one side of the view volume.
bool box_in_view(const M4& view_proj, V3 min, V3 max);

} // namespace drive
