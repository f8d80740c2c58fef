// What a model measured of the car's body after the last step, for the gameplay assists
// (core/assists.hpp): its velocity and rotation in the vehicle frame, and which way is up.
#pragma once

#include "vde/vehicle_settings.hpp"

namespace vde::core {

struct BodySample {
    double forward_speed_m_s = 0.0; // CG velocity along the body's x, m/s
    double lateral_speed_m_s = 0.0; // CG velocity along the body's y (left), m/s
    double normal_speed_m_s = 0.0;  // CG velocity along the body's z (up), m/s
    Vec3 angular_velocity_rad_s;    // body frame: roll rate (x), pitch rate (y), yaw rate (z), rad/s
    Vec3 up_in_body{0.0, 0.0, 1.0}; // the world's up direction in the body frame, unit
};

} // namespace vde::core
