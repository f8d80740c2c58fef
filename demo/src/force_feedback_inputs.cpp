#include "force_feedback_inputs.hpp"

#include <algorithm>
#include <cmath>

namespace drive {
namespace {

// World to vehicle frame: the inverse rotation of the state's orientation (unit quaternion).
vde::Vec3 to_vehicle(const vde::Quat& q, const vde::Vec3& v) {
    // Rotating by the conjugate: v' = v + 2·u×(u×v − w·v)... written with u = −(x, y, z).
    const double ux = -q.x, uy = -q.y, uz = -q.z, w = q.w;
    const double tx = 2.0 * (uy * v.z - uz * v.y), ty = 2.0 * (uz * v.x - ux * v.z), tz = 2.0 * (ux * v.y - uy * v.x);
    return {v.x + w * tx + (uy * tz - uz * ty), v.y + w * ty + (uz * tx - ux * tz), v.z + w * tz + (ux * ty - uy * tx)};
}

} // namespace

ForceFeedbackCar force_feedback_car(const vde::VehicleState& state, std::span<const vde::CollisionEvent> events,
                                    vde::VehicleId id, double mass_kg, double trail_m, double scrub_m) {
    ForceFeedbackCar c;
    c.steering_torque_nm = state.steering_torque_nm;
    c.speed_m_s = state.forward_speed_m_s;
    // Texture: the front axle's wheels on the ground, their mean roughness; the roughest one's bumps.
    int n = 0;
    double rough = 0.0, roughest = -1.0;
    for (const vde::WheelState& w : state.wheels) {
        if (w.axle != 0 || !w.in_contact) continue;
        const SurfaceFeel t = surface_feel(static_cast<int>(w.surface_class));
        rough += t.roughness;
        ++n;
        if (t.roughness > roughest) {
            roughest = t.roughness;
            c.texture_wavelength_m = t.wavelength_m;
        }
    }
    c.texture_roughness = n > 0 ? rough / n : 0.0;
    if (!(mass_kg > 0.0)) return c;
    const double lever = std::hypot(trail_m, scrub_m);
    for (const vde::CollisionEvent& e : events) {
        if (e.vehicle != id) continue;
        const vde::Vec3 j = to_vehicle(state.orientation, e.impulse_vector_n_s);
        if (e.vehicle_part >= 0) {
            const auto k = static_cast<std::size_t>(e.vehicle_part);
            if (k >= state.wheels.size() || state.wheels[k].axle != 0) continue;
            // Wheel order is left before right on an axle; a single front wheel has no side.
            const bool two = state.wheels.size() > 1 && state.wheels[1].axle == 0;
            const double side = !two ? 0.0 : (k == 0 ? 1.0 : -1.0);
            if (lever > 0.0)
                c.jolt_dv_m_s += (-j.y * trail_m - side * scrub_m * j.x) / (lever * mass_kg);
            else
                c.jolt_dv_m_s += -side * j.x / mass_kg;
        } else {
            const vde::Vec3 r = to_vehicle(state.orientation, {e.point_m.x - state.position.x,
                                                               e.point_m.y - state.position.y,
                                                               e.point_m.z - state.position.z});
            if (r.x > 0.0) c.jolt_dv_m_s += j.y / mass_kg;
        }
    }
    return c;
}

} // namespace drive
