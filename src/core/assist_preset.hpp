// The arcade-to-simulation preset of the gameplay assists (`preset` in [gameplay]): a blend b
// from 0 (simulation: every assist off) to 1 (arcade) sets each assist to b times its arcade
// strength, which is stated per unit of the vehicle's own mass, size and inertia so that one
// preset suits a kart and a bus alike. A file's explicit keys then override it.
#pragma once

#include "vde/vehicle_settings.hpp"

namespace vde::core {

// The arcade strengths, per unit of the vehicle (why each is what it is: docs/vehicle-format.md).
struct ArcadeAssists {
    static constexpr double steering_speed_m_s = 20.0;    // halfway to the minimum at 72 km/h, m/s
    static constexpr double steering_min_scale = 0.4;     // dimensionless
    static constexpr double counter_steer_gain = 0.5;     // rad/rad
    static constexpr double stability_gain_s_per_rad = 4.0; // full pedal at 0.25 rad/s of error, s/rad
    static constexpr double drift_max_slip_rad = 0.35;    // 20°
    static constexpr double drift_accel_per_s2 = 20.0;    // yaw acceleration per radian of excess slip, 1/s²
    static constexpr double air_accel_rad_s2 = 4.0;       // pitch and roll acceleration at full input, rad/s²
    static constexpr double righting_weight_share = 1.5;  // × m·g·(width/2), the moment that lifts the car off its side
};

// Writes the preset's values into gameplay from the body's mass, width and inertia; blend in [0, 1].
void apply_assist_preset(GameplaySettings& gameplay, const BodySettings& body, double blend, double gravity_m_s2);

} // namespace vde::core
