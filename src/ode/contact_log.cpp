#include "ode/contact_log.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "ode/vec_math.hpp"

namespace vde::ode {

bool ContactLog::Key::operator<(const Key& k) const {
    return std::tie(vehicle, part, other, other_id, other_part) < std::tie(k.vehicle, k.part, k.other, k.other_id, k.other_part);
}

void ContactLog::begin_step() {
    touched_before_.swap(touching_);
    touching_.clear();
    records_.clear();
    used_ = 0;
}

void ContactLog::add(dWorldID world, dJointGroupID group, const dContactGeom& geom, const PartyTag* t1,
                     const PartyTag* t2, const ContactMaterial& m1, const ContactMaterial& m2) {
    dContact c{};
    c.geom = geom;
    c.surface.mode = dContactApprox1;
    c.surface.mu = m1.friction * m2.friction;
    const double e = std::max(m1.restitution, m2.restitution);
    if (e > 0.0) {
        c.surface.mode |= dContactBounce;
        c.surface.bounce = e;
        c.surface.bounce_vel = 0.1; // m/s: slower impacts do not bounce, so resting contacts settle
    }
    dJointID j = dJointCreateContact(world, group, &c);
    dJointAttach(j, dGeomGetBody(geom.g1), dGeomGetBody(geom.g2));
    record(j, geom, t1, t2);
}

const dJointFeedback* ContactLog::record(dJointID j, const dContactGeom& geom, const PartyTag* t1, const PartyTag* t2,
                                        int zone, double crush_m) {
    const dBodyID b1 = dGeomGetBody(geom.g1), b2 = dGeomGetBody(geom.g2);
    const bool car1 = t1 && t1->kind == ContactOther::vehicle;
    const bool car2 = t2 && t2->kind == ContactOther::vehicle;
    if (!car1 && !car2) return nullptr;
    // The car with the lower index names a car-to-car event.
    const bool first = car1 && (!car2 || t1->id < t2->id || (t1->id == t2->id && t1->part <= t2->part));
    const PartyTag* mine = first ? t1 : t2;
    const PartyTag* other = first ? t2 : t1;
    if (used_ == feedback_.size()) feedback_.emplace_back();
    dJointFeedback* fb = &feedback_[used_++];
    dJointSetFeedback(j, fb);

    Record r;
    r.key = {mine->id, mine->part, other ? other->kind : ContactOther::terrain, other ? other->id : -1,
             other && other->kind == ContactOther::vehicle ? other->part : -1};
    r.feedback = fb;
    r.vehicle_is_body1 = first;
    r.point = to_vec(geom.pos);
    // ODE's normal pushes g1 away from g2.
    r.normal = first ? to_vec(geom.normal) : -1.0 * to_vec(geom.normal);
    const dBodyID mb = first ? b1 : b2, ob = first ? b2 : b1;
    dVector3 vm{0, 0, 0}, vo{0, 0, 0};
    if (mb) dBodyGetPointVel(mb, geom.pos[0], geom.pos[1], geom.pos[2], vm);
    if (ob) dBodyGetPointVel(ob, geom.pos[0], geom.pos[1], geom.pos[2], vo);
    r.approach_m_s = -dot(to_vec(vm) - to_vec(vo), r.normal);
    r.zone = zone;
    r.crush_m = crush_m;
    records_.push_back(r);
    return fb;
}

void ContactLog::record_impulse(const PartyTag& vehicle, const PartyTag* other, const Vec3& point,
                                const Vec3& normal_into_car, const Vec3& impulse_n_s, double approach_m_s, int zone,
                                double crush_m) {
    Record r;
    r.key = {vehicle.id, vehicle.part, other ? other->kind : ContactOther::terrain, other ? other->id : -1,
             other && other->kind == ContactOther::vehicle ? other->part : -1};
    r.feedback = nullptr;
    r.vehicle_is_body1 = true;
    r.point = point;
    r.normal = normal_into_car;
    r.approach_m_s = approach_m_s;
    r.fixed_impulse = impulse_n_s;
    r.zone = zone;
    r.crush_m = crush_m;
    records_.push_back(r);
}

void ContactLog::collect(double step_s, double min_impulse_n_s, std::vector<CollisionEvent>& out) {
    out.clear();
    struct Sum {
        Key key;
        double impulse = 0.0, approach = -1e300;
        Vec3 first_point, weighted_point, normal, vector;
        int zone = -1;
        double crush = 0.0;
    };
    std::vector<Sum> sums;
    for (const Record& r : records_) {
        auto it = std::find_if(sums.begin(), sums.end(), [&](const Sum& s) { return s.key == r.key; });
        if (it == sums.end()) {
            Sum fresh;
            fresh.key = r.key;
            fresh.first_point = r.point;
            sums.push_back(fresh);
            it = sums.end() - 1;
        }
        Vec3 impulse = r.fixed_impulse;
        if (r.feedback) {
            const dReal* f = r.vehicle_is_body1 ? r.feedback->f1 : r.feedback->f2;
            impulse = step_s * Vec3{f[0], f[1], f[2]};
        }
        if (r.zone >= 0) {
            it->zone = r.zone;
            it->crush = std::max(it->crush, r.crush_m);
        }
        const double jn = std::max(0.0, dot(impulse, r.normal));
        it->impulse += jn;
        it->weighted_point = it->weighted_point + jn * r.point;
        it->normal = it->normal + r.normal;
        it->vector = it->vector + impulse;
        it->approach = std::max(it->approach, r.approach_m_s);
    }
    for (const Sum& s : sums) touching_.push_back(s.key);
    std::sort(touching_.begin(), touching_.end());
    for (const Sum& s : sums) {
        const bool began = !std::binary_search(touched_before_.begin(), touched_before_.end(), s.key);
        if (!began && s.impulse < min_impulse_n_s) continue;
        CollisionEvent e;
        e.vehicle = s.key.vehicle;
        e.vehicle_part = s.key.part;
        e.other = s.key.other;
        e.other_id = s.key.other_id;
        e.other_part = s.key.other_part;
        e.point_m = s.impulse > 0.0 ? (1.0 / s.impulse) * s.weighted_point : s.first_point;
        e.normal = normalised(s.normal);
        e.impulse_n_s = s.impulse;
        e.impulse_vector_n_s = s.vector;
        e.relative_speed_m_s = s.approach;
        e.began = began;
        e.crush_zone = s.zone;
        e.crush_m = s.crush;
        out.push_back(e);
    }
}

} // namespace vde::ode
