#include "ode/crush_body.hpp"

#include <algorithm>
#include <cmath>

#include "ode/vec_math.hpp"

namespace vde::ode {

namespace {
// A contact belongs to a zone when its push is within 45° of the zone's inward direction.
constexpr double zone_cone_cos = 0.7071;
} // namespace

CrushBody::CrushBody(const std::vector<CrushZoneSettings>& zones, dBodyID chassis, const PartyTag* tag)
    : chassis_(chassis), tag_(tag) {
    for (const CrushZoneSettings& z : zones) zones_.emplace_back(z);
    hits_.resize(zones_.size());
}

int CrushBody::zone_of(const Vec3& n_world) const {
    // Into the car's frame: Rᵀ n.
    const dReal* R = dBodyGetRotation(chassis_);
    const Vec3 n{R[0] * n_world.x + R[4] * n_world.y + R[8] * n_world.z,
                 R[1] * n_world.x + R[5] * n_world.y + R[9] * n_world.z,
                 R[2] * n_world.x + R[6] * n_world.y + R[10] * n_world.z};
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        // The inward push on each zone: a front hit pushes the car backwards (−x), and so on.
        double along = 0.0;
        switch (zones_[k].settings().side) {
        case CrushSide::front: along = -n.x; break;
        case CrushSide::rear: along = n.x; break;
        case CrushSide::left: along = -n.y; break;
        case CrushSide::right: along = n.y; break;
        case CrushSide::roof: along = -n.z; break;
        }
        if (along >= zone_cone_cos) return static_cast<int>(k);
    }
    return -1;
}

bool CrushBody::take(dContactGeom& geom, bool body_is_g1, const PartyTag* other) {
    const Vec3 n = body_is_g1 ? to_vec(geom.normal) : -1.0 * to_vec(geom.normal);
    const int k = zone_of(n);
    if (k < 0) return false;
    const core::CrushZone& z = zones_[static_cast<std::size_t>(k)];
    if (geom.depth > z.settings().max_crush_m) {
        // Bottomed out: rigid past the structure's depth.
        geom.depth -= z.settings().max_crush_m;
        return false;
    }
    Hit& h = hits_[static_cast<std::size_t>(k)];
    if (!h.any || geom.depth > h.depth) {
        h.any = true;
        h.depth = geom.depth;
        h.point = to_vec(geom.pos);
        h.normal = n;
        h.other = dGeomGetBody(body_is_g1 ? geom.g2 : geom.g1);
        h.other_is_terrain = other == nullptr;
        if (other) h.other_tag = *other;
    }
    return true;
}

void CrushBody::apply(ContactLog& log, double step_s) {
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        Hit& h = hits_[k];
        if (!h.any) continue;
        const double f = zones_[k].force(h.depth);
        const Vec3 force = f * h.normal;
        dBodyAddForceAtPos(chassis_, force.x, force.y, force.z, h.point.x, h.point.y, h.point.z);
        if (h.other) dBodyAddForceAtPos(h.other, -force.x, -force.y, -force.z, h.point.x, h.point.y, h.point.z);
        dVector3 vm{0, 0, 0}, vo{0, 0, 0};
        dBodyGetPointVel(chassis_, h.point.x, h.point.y, h.point.z, vm);
        if (h.other) dBodyGetPointVel(h.other, h.point.x, h.point.y, h.point.z, vo);
        const double approach = -dot(to_vec(vm) - to_vec(vo), h.normal);
        log.record_impulse(*tag_, h.other_is_terrain ? nullptr : &h.other_tag, h.point, h.normal, step_s * force,
                           approach, static_cast<int>(k), h.depth);
        h = Hit{};
    }
}

void CrushBody::repair() {
    for (core::CrushZone& z : zones_) z.repair();
}

} // namespace vde::ode
