#include "ode/wheel_contact.hpp"

#include <algorithm>
#include <array>
#include <mutex>

#include "ode/ode_context.hpp"
#include "ode/suspension_mapping.hpp"
#include "ode/uncapped_push.hpp"
#include "ode/vec_math.hpp"

namespace vde::ode {

namespace {
constexpr int max_candidates = 16;

// The point of the disk deepest along -n.
Vec3 lowest_point(const Vec3& centre, const Vec3& axle, double radius, const Vec3& n) {
    const Vec3 in_plane = normalised(n - dot(n, axle) * axle);
    return centre - radius * in_plane;
}

bool inside_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
    // Same-side tests against each edge, with a tolerance so a point on a shared edge counts for
    // both neighbours.
    const double eps = -1e-9;
    return dot(cross(b - a, p - a), n) >= eps && dot(cross(c - b, p - b), n) >= eps &&
           dot(cross(a - c, p - c), n) >= eps;
}

// The disk against one candidate triangle: keeps the deepest contact in best when the disk's
// lowest point (along the face's normal) lies over the face. Returns whether it does.
bool against_face(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& centre, const Vec3& axle, double radius,
                  std::optional<WheelContact>& best) {
    Vec3 normal = normalised(cross(b - a, c - a));
    if (normal.z < 0.0) normal = -1.0 * normal;
    const Vec3 q = lowest_point(centre, axle, radius, normal);
    if (!inside_triangle(q, a, b, c, normal)) return false;
    const double depth = dot(a - q, normal);
    if (depth > 0.0 && (!best || depth > best->depth)) best = WheelContact{q + depth * normal, normal, depth};
    return true;
}
} // namespace

std::optional<WheelContact> find_wheel_contact(dGeomID wheel_geom, dGeomID terrain_geom, const Vec3& centre,
                                               const Vec3& axle, double radius) {
    std::array<dContactGeom, max_candidates> raw{};
    int n = 0;
    {
        const std::lock_guard lock(shared_state_mutex()); // the trimesh collider's one global cache
        n = dCollide(wheel_geom, terrain_geom, max_candidates, raw.data(), sizeof(dContactGeom));
    }
    if (n <= 0) return std::nullopt;

    std::optional<WheelContact> best;
    auto consider = [&](const Vec3& normal, const Vec3& point_on_plane) {
        const Vec3 q = lowest_point(centre, axle, radius, normal);
        const double depth = dot(point_on_plane - q, normal);
        if (depth <= 0.0 || (best && depth <= best->depth)) return;
        best = WheelContact{q + depth * normal, normal, depth};
    };

    const int cls = dGeomGetClass(terrain_geom);
    if (cls == dPlaneClass) {
        dVector4 p;
        dGeomPlaneGetParams(terrain_geom, p);
        const Vec3 normal{p[0], p[1], p[2]};
        consider(normal, p[3] * normal);
        return best;
    }
    if (cls != dTriMeshClass) {
        // Any other terrain shape: trust the collider's deepest contact.
        for (int i = 0; i < n; ++i) {
            const Vec3 normal = to_vec(raw[i].normal);
            if (!best || raw[i].depth > best->depth)
                best = WheelContact{to_vec(raw[i].pos), normal, raw[i].depth};
        }
        return best;
    }

    bool any_face = false;
    for (int i = 0; i < n; ++i) {
        // dCollide(wheel, trimesh): the triangle index is in side2.
        const int tri = raw[i].side2;
        if (tri < 0) continue;
        dVector3 v0, v1, v2;
        dGeomTriMeshGetTriangle(terrain_geom, tri, &v0, &v1, &v2);
        any_face = against_face(to_vec(v0), to_vec(v1), to_vec(v2), centre, axle, radius, best) || any_face;
    }
    if (!any_face) {
        // The disk's lowest point is over no candidate face: an edge or a cliff lip. The
        // collider's own contact is then the honest one.
        for (int i = 0; i < n; ++i)
            if (!best || raw[i].depth > best->depth)
                best = WheelContact{to_vec(raw[i].pos), to_vec(raw[i].normal), raw[i].depth};
    }
    return best;
}

std::optional<WheelContact> find_wheel_contact_on_grid(const core::HeightGrid& grid, dGeomID wheel_geom,
                                                       dGeomID terrain_geom, const Vec3& centre, const Vec3& axle,
                                                       double radius) {
    dReal box[6];
    dGeomGetAABB(wheel_geom, box);
    const core::HeightGrid::CellRange cells = grid.cells_under(box[0], box[1], box[2], box[3]);
    // Off the grid, or above every vertex under it: no triangle can reach the tyre, so the
    // collider would find nothing either.
    if (!cells.found || box[4] > cells.max_height_m) return std::nullopt;
    std::optional<WheelContact> best;
    for (int k = cells.k0; k <= cells.k1; ++k)
        for (int i = cells.i0; i <= cells.i1; ++i) {
            const int c = k * (grid.nx() - 1) + i;
            for (int t = 2 * c; t <= 2 * c + 1; ++t) {
                const std::array<Vec3, 3> v = grid.triangle(t);
                against_face(v[0], v[1], v[2], centre, axle, radius, best);
            }
        }
    if (best) return best;
    // No face under the tyre holds its lowest point deeper than the face: it is just clear of the
    // ground, or over an edge or a cliff lip, where the collider's own contact is the honest one.
    return find_wheel_contact(wheel_geom, terrain_geom, centre, axle, radius);
}

void set_tyre_normal_row(dSurfaceParameters& surface, double depth_m, double k, double c, double h) {
    const ErpCfm p = spring_damper_to_erp_cfm(k, c, h);
    set_uncapped_spring(surface, p.erp, p.cfm, depth_m, h);
}

bool spring_push_capped(const dSurfaceParameters& surface, double opening_speed_m_s, double max_vel) {
    return surface.motionN > max_vel && opening_speed_m_s >= surface.motionN;
}

} // namespace vde::ode
