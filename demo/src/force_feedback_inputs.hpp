// What the force feedback takes from the car each frame besides the steering torque: the road
// texture from the surface under the front wheels and the jolts from this frame's collisions
// (kerbs are world objects, so a kerb strike is a collision of a wheel). Pure: the tests give it
// states and events made in code.
#pragma once

#include <span>

#include "force_feedback.hpp"
#include "vde/simulation.hpp"
#include "vde/vehicle_state.hpp"

namespace drive {

struct ForceFeedbackCar {
    double steering_torque_nm = 0.0; // VehicleState::steering_torque_nm
    double speed_m_s = 0.0;          // forward speed, m/s
    double texture_roughness = 0.0;  // ForceFeedbackTarget's
    double texture_wavelength_m = 1.0;
    double jolt_dv_m_s = 0.0;        // signed velocity change of this frame's hits, positive pushing the rim left, m/s
};

// state: the player's car; events: this frame's collisions (any car's; only vehicle `id`'s count);
// mass_kg: its mass, so a hit is felt as the velocity change J/m it gives, the same on a kart
// and a bus.
// trail_m, scrub_m: the car's mechanical trail and scrub radius ([steering.column]; 0 without
// one), which decide which way a hit on a front wheel turns it.
//   - a front wheel hit (a kerb, a wall): the impulse's moment about the steering axis, −J_y·t_m
//     (sideways, through the trail) − side·d·J_x (along, through the scrub radius: a kerb's
//     backward blow on the left wheel turns it left), felt as its share of |J|/m;
//   - a body hit ahead of the CG: the nose moves sideways under the front wheels, which trail
//     behind their steering axes and so follow it, J_y/m (a push to the right turns the rim
//     right); behind the CG, nothing.
// Positive turns the rim left. Without a column a wheel hit is felt along only: −side·J_x/m.
ForceFeedbackCar force_feedback_car(const vde::VehicleState& state, std::span<const vde::CollisionEvent> events,
                                    vde::VehicleId id, double mass_kg, double trail_m, double scrub_m);

} // namespace drive
