#include "object_renderer.hpp"

#include <algorithm>
#include <array>

namespace drive {

bool box_in_view(const M4& vp, V3 lo, V3 hi) {
    // Clip space: inside is -w <= x, y, z <= w. Count, per plane, the corners outside it.
    std::array<int, 6> outside{};
    for (int i = 0; i < 8; ++i) {
        const V4 c = vp * V4{(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z, 1.0f};
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < -c.w;
        outside[5] += c.z > c.w;
    }
    return std::none_of(outside.begin(), outside.end(), [](int n) { return n == 8; });
}

namespace {
float distance_to_box(V3 p, V3 lo, V3 hi) {
    const V3 d{std::max({lo.x - p.x, 0.0f, p.x - hi.x}), std::max({lo.y - p.y, 0.0f, p.y - hi.y}),
               std::max({lo.z - p.z, 0.0f, p.z - hi.z})};
    return length(d);
}
} // namespace

ObjectRenderer::ObjectRenderer(const ObjectBatches& b) {
    for (const StaticChunk& c : b.chunks)
        chunks_.push_back({GpuMesh(c.mesh), GpuMesh(c.coarse), c.mesh.min, c.mesh.max, c.mesh.indices.size() / 3,
                           c.coarse.indices.size() / 3});
    for (const PropMesh& p : b.props)
        props_.push_back({p.object_id, GpuMesh(p.mesh), p.bound_radius_m, p.mesh.indices.size() / 3});
}

void ObjectRenderer::draw(MeshRenderer& r, const M4& vp, V3 eye, const ObjectPose& pose) {
    stats_ = {};
    stats_.chunks_total = static_cast<int>(chunks_.size());
    stats_.props_total = static_cast<int>(props_.size());
    const M4 identity;
    // Matt surfaces: bark, leaves, stone and plaster have next to no highlight.
    constexpr float shininess = 12.0f, spec = 0.05f;
    for (const Chunk& c : chunks_) {
        const float d = distance_to_box(eye, c.min, c.max);
        if (d > draw_distance_m || !box_in_view(vp, c.min, c.max)) continue;
        const bool coarse = d > coarse_distance_m;
        r.draw(coarse ? c.coarse : c.mesh, identity, shininess, spec);
        ++stats_.chunks_drawn;
        stats_.chunks_coarse += coarse;
        stats_.triangles_drawn += coarse ? c.coarse_triangles : c.triangles;
    }
    for (const Prop& p : props_) {
        const vde::ObjectState s = pose(p.object_id);
        const V3 centre = to_v3(s.position_m), reach{p.bound_radius_m, p.bound_radius_m, p.bound_radius_m};
        if (distance_to_box(eye, centre - reach, centre + reach) > draw_distance_m ||
            !box_in_view(vp, centre - reach, centre + reach))
            continue;
        // Plastic cones and painted barrels have a little shine.
        r.draw(p.mesh, object_transform(s), 30.0f, 0.2f);
        ++stats_.props_drawn;
        stats_.triangles_drawn += p.triangles;
    }
}

} // namespace drive
