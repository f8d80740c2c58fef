#include "ode/crush_body.hpp"

#include <algorithm>
#include <cmath>

#include "ode/vec_math.hpp"

namespace vde::ode {

namespace {
// A contact belongs to a zone when its push is within 45° of the zone's inward direction.
constexpr double zone_cone_cos = 0.7071;
// Below this sliding speed a zone's friction is eased in linearly, m/s.
constexpr double slip_speed_m_s = 0.05;
// A terrain contact approaching slower than this is a body resting or sliding on the ground, not
// an impact (the speed below which rigid contacts do not bounce, contact_log.cpp), m/s. Below it
// a resting car's per-step settling would otherwise creep into its crush.
constexpr double resting_speed_m_s = 0.1;
// The most contacts one body-terrain collision gives (OdeVehicle::add_body_contacts).
constexpr std::size_t max_terrain_contacts = 8;
// The narrowest engaged width: a contact that exists has some width, and the floor keeps the
// force finite for one that only grazes the face's edge, m. Such a hit crushes to the zone's
// depth at once, and the rigid contact takes the rest.
constexpr double min_engaged_width_m = 0.01;

// The span of a geom along the unit line u, m: exact for a box, its bounding box's otherwise.
void span_on(dGeomID g, const Vec3& u, double& lo, double& hi) {
    double centre = 0.0, half = 0.0;
    if (dGeomGetClass(g) == dBoxClass) {
        dVector3 lengths;
        dGeomBoxGetLengths(g, lengths);
        const dReal* R = dGeomGetRotation(g);
        centre = dot(to_vec(dGeomGetPosition(g)), u);
        for (int i = 0; i < 3; ++i) half += 0.5 * lengths[i] * std::abs(u.x * R[i] + u.y * R[4 + i] + u.z * R[8 + i]);
    } else {
        dReal aabb[6];
        dGeomGetAABB(g, aabb);
        centre = 0.5 * ((aabb[0] + aabb[1]) * u.x + (aabb[2] + aabb[3]) * u.y + (aabb[4] + aabb[5]) * u.z);
        half = 0.5 * ((aabb[1] - aabb[0]) * std::abs(u.x) + (aabb[3] - aabb[2]) * std::abs(u.y) +
                      (aabb[5] - aabb[4]) * std::abs(u.z));
    }
    lo = centre - half;
    hi = centre + half;
}
} // namespace

CrushBody::CrushBody(const std::vector<CrushZoneSettings>& zones, const std::vector<ZoneFace>& faces, dBodyID chassis,
                     const PartyTag* tag, double mass_kg, double step_s)
    : faces_(faces), chassis_(chassis), tag_(tag) {
    // The zone's force is explicit: a spring k on the car's mass m integrates stably while
    // sqrt(k/m)·h < 2. Past sqrt(k/m)·h = 0.7 the law's slopes are softened to k = m/(2h²): a long
    // step gives a springier crash rather than an unstable one (at 2 ms no shipped car's zone is
    // touched; docs/crash.md).
    const double k_max = 0.5 * mass_kg / (step_s * step_s);
    for (CrushZoneSettings z : zones) {
        z.rebound_b_n_per_m2 = std::min(z.rebound_b_n_per_m2, k_max / z.width_m);
        z.b_n_per_m2 = std::min(z.b_n_per_m2, z.rebound_b_n_per_m2);
        zones_.emplace_back(z);
    }
    hits_.resize(zones_.size());
    terrain_work_.assign(zones_.size(), 0.0);
    own_feedback_.resize(max_terrain_contacts);
    terrain_.reserve(max_terrain_contacts);
}

bool CrushBody::face_span(std::size_t k, Vec3& across, double& lo, double& hi) const {
    const ZoneFace& f = faces_[k];
    if (f.across.x == 0.0 && f.across.y == 0.0 && f.across.z == 0.0) return false;
    across = rotate(dBodyGetRotation(chassis_), f.across);
    const double centre = dot(to_vec(dBodyGetPosition(chassis_)), across) + f.centre_m;
    const double half = 0.5 * zones_[k].settings().width_m;
    lo = centre - half;
    hi = centre + half;
    return true;
}

double CrushBody::engaged_width(std::size_t k, dGeomID other, const CrushBody* other_body, int other_zone) const {
    const double full = zones_[k].settings().width_m;
    Vec3 u;
    double lo = 0.0, hi = 0.0;
    if (!other || !face_span(k, u, lo, hi)) return full;
    double olo = 0.0, ohi = 0.0;
    Vec3 ou;
    if (other_body && other_zone >= 0 &&
        other_body->face_span(static_cast<std::size_t>(other_zone), ou, olo, ohi) && std::abs(dot(ou, u)) > zone_cone_cos) {
        // The other car's face along the same line (a nose into a nose, or into a side).
        if (dot(ou, u) < 0.0) {
            const double t = olo;
            olo = -ohi;
            ohi = -t;
        }
    } else {
        span_on(other, u, olo, ohi);
    }
    return std::clamp(std::min(hi, ohi) - std::max(lo, olo), min_engaged_width_m, full);
}

int CrushBody::terrain_zone(dContactGeom& geom) const {
    const int k = zone_of(to_vec(geom.normal));
    if (k >= 0) geom.depth -= zones_[static_cast<std::size_t>(k)].residual_m();
    return k;
}

void CrushBody::note_terrain(int zone, const dContactGeom& geom, dJointID joint, const dJointFeedback* fb) {
    if (terrain_.size() == max_terrain_contacts) return;
    if (!fb) {
        dJointFeedback* own = &own_feedback_[terrain_.size()];
        dJointSetFeedback(joint, own);
        fb = own;
    }
    TerrainTouch t;
    t.zone = zone;
    t.point = to_vec(geom.pos);
    t.normal = to_vec(geom.normal); // the chassis is g1: ODE's normal pushes it, into the car
    dVector3 v{0, 0, 0};
    dBodyGetPointVel(chassis_, geom.pos[0], geom.pos[1], geom.pos[2], v);
    t.approach_m_s = -dot(to_vec(v), t.normal);
    t.feedback = fb;
    terrain_.push_back(t);
}

void CrushBody::finish_terrain(double step_s) {
    if (terrain_.empty()) return;
    // An impulse J along the normal changes the kinetic energy by J·(v_before + v_after)/2 at its
    // point; summed over the points that is the energy the rigid contact took out of the motion,
    // which the crushing structure absorbs.
    for (const TerrainTouch& t : terrain_) {
        if (t.approach_m_s < resting_speed_m_s) continue;
        const double jn = step_s * dot(to_vec(t.feedback->f1), t.normal);
        dVector3 v{0, 0, 0};
        dBodyGetPointVel(chassis_, t.point.x, t.point.y, t.point.z, v);
        const double after = -dot(to_vec(v), t.normal);
        terrain_work_[static_cast<std::size_t>(t.zone)] += std::max(0.0, jn) * std::max(0.0, 0.5 * (t.approach_m_s + after));
    }
    terrain_.clear();
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        zones_[k].absorb(terrain_work_[k]);
        terrain_work_[k] = 0.0;
    }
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

bool CrushBody::take(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) {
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
        h.other_geom = body_is_g1 ? geom.g2 : geom.g1;
        h.other = dGeomGetBody(h.other_geom);
        h.other_is_terrain = other == nullptr;
        if (other) h.other_tag = *other;
        h.friction = friction;
    }
    return true;
}

bool CrushBody::take_car(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) {
    auto* other_body = dynamic_cast<CrushBody*>(other->crush);
    const Vec3 n = body_is_g1 ? to_vec(geom.normal) : -1.0 * to_vec(geom.normal);
    const int mine = zone_of(n);
    const int theirs = other_body ? other_body->zone_of(-1.0 * n) : -1;
    if (mine < 0 && theirs < 0) return false;
    const double room = (mine >= 0 ? zones_[static_cast<std::size_t>(mine)].settings().max_crush_m : 0.0) +
                        (theirs >= 0 ? other_body->zones_[static_cast<std::size_t>(theirs)].settings().max_crush_m : 0.0);
    if (geom.depth > room) {
        // Both structures have given their full depth: rigid past it.
        geom.depth -= room;
        return false;
    }
    const dGeomID other_geom = body_is_g1 ? geom.g2 : geom.g1;
    const dBodyID other_id = dGeomGetBody(other_geom);
    auto it = std::find_if(car_hits_.begin(), car_hits_.end(), [&](const CarHit& h) {
        return h.zone == mine && h.other_zone == theirs && h.other == other_id;
    });
    if (it == car_hits_.end()) {
        car_hits_.push_back({mine, theirs, other_body, other_id, other_geom, *other, -1.0, {}, {}, friction});
        it = car_hits_.end() - 1;
    }
    if (geom.depth > it->depth) {
        it->depth = geom.depth;
        it->point = to_vec(geom.pos);
        it->normal = n;
    }
    return true;
}

void CrushBody::apply_car_hit(CarHit& h, ContactLog& log, double step_s) {
    core::CrushZone* a = h.zone >= 0 ? &zones_[static_cast<std::size_t>(h.zone)] : nullptr;
    core::CrushZone* b = h.other_zone >= 0 ? &h.other_body->zones_[static_cast<std::size_t>(h.other_zone)] : nullptr;
    // In series the two zones carry one force: split the overlap where they balance. Each law is
    // non-decreasing in its own crush, so their difference is monotone in this car's share.
    // Both faces meet over one width: the overlap of the two (or of this face and the other
    // car's box, where that side is rigid).
    const double w = a ? engaged_width(static_cast<std::size_t>(h.zone), h.other_geom, h.other_body, h.other_zone)
                       : h.other_body->engaged_width(static_cast<std::size_t>(h.other_zone),
                                                     dBodyGetFirstGeom(chassis_), nullptr, -1);
    double mine = a ? h.depth : 0.0;
    if (a && b) {
        double lo = 0.0, hi = h.depth;
        for (int k = 0; k < 50; ++k) {
            const double mid = 0.5 * (lo + hi);
            if (a->force_at(mid, w) < b->force_at(h.depth - mid, w)) lo = mid;
            else hi = mid;
        }
        mine = 0.5 * (lo + hi);
    }
    const double theirs = h.depth - mine;
    const double fa = a ? a->force(mine, w) : 0.0, fb = b ? b->force(theirs, w) : 0.0;
    const double f = a && b ? 0.5 * (fa + fb) : (a ? fa : fb);
    double approach = 0.0;
    const Vec3 force = push(f, h.point, h.normal, h.friction, h.other, approach);
    // The lower-index car names a car-to-car event, as for rigid contacts (contact_log.cpp).
    if (tag_->id < h.other_tag.id)
        log.record_impulse(*tag_, &h.other_tag, h.point, h.normal, step_s * force, approach, h.zone, mine);
    else
        log.record_impulse(h.other_tag, tag_, h.point, -1.0 * h.normal, -step_s * force, approach, h.other_zone,
                           theirs);
}

void CrushBody::apply(ContactLog& log, double step_s) {
    for (CarHit& h : car_hits_) apply_car_hit(h, log, step_s);
    car_hits_.clear();
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        Hit& h = hits_[k];
        if (!h.any) continue;
        const double f = zones_[k].force(h.depth, engaged_width(k, h.other_geom, nullptr, -1));
        double approach = 0.0;
        const Vec3 force = push(f, h.point, h.normal, h.friction, h.other, approach);
        log.record_impulse(*tag_, h.other_is_terrain ? nullptr : &h.other_tag, h.point, h.normal, step_s * force,
                           approach, static_cast<int>(k), h.depth);
        h = Hit{};
    }
}

Vec3 CrushBody::push(double f, const Vec3& p, const Vec3& n, double mu, dBodyID other, double& approach_m_s) {
    // A crushing body still scrapes along what it hit: Coulomb friction μ·F against the sliding
    // velocity, eased in below slip_speed so a body at rest on it does not chatter.
    dVector3 vm{0, 0, 0}, vo{0, 0, 0};
    dBodyGetPointVel(chassis_, p.x, p.y, p.z, vm);
    if (other) dBodyGetPointVel(other, p.x, p.y, p.z, vo);
    const Vec3 rel = to_vec(vm) - to_vec(vo);
    approach_m_s = -dot(rel, n);
    const Vec3 slide = rel - dot(rel, n) * n;
    const double speed = length(slide);
    Vec3 force = f * n;
    if (mu > 0.0 && speed > 0.0) force = force - (mu * f * std::min(1.0, speed / slip_speed_m_s) / speed) * slide;
    dBodyAddForceAtPos(chassis_, force.x, force.y, force.z, p.x, p.y, p.z);
    if (other) dBodyAddForceAtPos(other, -force.x, -force.y, -force.z, p.x, p.y, p.z);
    return force;
}

void CrushBody::repair() {
    for (core::CrushZone& z : zones_) z.repair();
}

} // namespace vde::ode
