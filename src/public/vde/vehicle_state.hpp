// What a model reports about one car after a step. SI units.
#pragma once

#include <vector>

#include "vde/surfaces.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde {

struct Quat {
    double w = 1.0;
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

struct Pose {
    Vec3 position;    // of the vehicle-frame origin, world frame, m
    double yaw_rad = 0.0; // heading about world z, rad (only used to place a car)
    // Turned further about the car's long axis after it is laid on the ground's slope, rad:
    // π/2 on its left side, π on its roof (for crash and self-righting tests; the ODE car only).
    double roll_rad = 0.0;
};

// Wheels are listed axle by axle from the front, left before right (a single wheel on the centre
// line is one entry), so a four-wheel car's are these:
enum WheelIndex { front_left = 0, front_right = 1, rear_left = 2, rear_right = 3 };

struct WheelState {
    int axle = 0;                  // index into VehicleSettings::axles
    double spin_rad_s = 0.0;       // rotation rate about the axle, positive rolling forward, rad/s
    double steer_rad = 0.0;        // road-wheel angle, positive left, rad
    double slip_ratio = 0.0;       // (omega R - v_x) / |v_x|, dimensionless
    double slip_angle_rad = 0.0;   // angle between wheel heading and contact-point velocity, rad
    double normal_load_n = 0.0;    // tyre normal force, N
    double longitudinal_force_n = 0.0; // tyre force along the wheel heading, N
    double lateral_force_n = 0.0;  // tyre force across the wheel heading, N
    double suspension_travel_m = 0.0; // compression from design ride height, positive in bump, m
    bool in_contact = false;
    // The surface under the wheel's contact (vde/surfaces.hpp): an index into
    // WorldSettings::surfaces (-1: the world's default base surface) and its class, for the
    // tyre sound and the HUD. Off the ground: the surface below the wheel.
    int surface = -1;
    SurfaceClass surface_class = SurfaceClass::asphalt;
    // Crash damage (VehicleSettings::damage): a bent suspension's offsets (toe positive turning
    // the wheel's front left, camber positive leaning its top left), a broken steering arm (the
    // wheel no longer follows the steering) and a flat tyre.
    double toe_offset_rad = 0.0;
    double camber_offset_rad = 0.0;
    bool steering_broken = false;
    bool tyre_flat = false;
};

// One crush zone's damage (VehicleSettings::crush_zones, same order).
struct CrushState {
    double deepest_m = 0.0;  // deepest dynamic crush so far, m
    double residual_m = 0.0; // permanent crush left once unloaded, m
};

struct VehicleState {
    double time_s = 0.0;
    Vec3 position;          // CG of the whole car, world frame, m
    Quat orientation;       // vehicle frame to world frame
    Vec3 velocity;          // CG velocity, world frame, m/s
    Vec3 angular_velocity;  // world frame, rad/s
    double forward_speed_m_s = 0.0; // velocity along the vehicle x axis, m/s
    double lateral_accel_m_s2 = 0.0;     // along vehicle y, m/s²
    double longitudinal_accel_m_s2 = 0.0; // along vehicle x, m/s²
    // The road's torque at the steering wheel, as the driver feels it (after the power assist):
    // what a force-feedback wheel should play. N·m, positive turning it left; 0 without a
    // [steering.column]
    double steering_torque_nm = 0.0;
    double steering_wheel_angle_rad = 0.0; // positive left, rad; 0 without a [steering.column]
    double engine_rpm = 0.0;
    bool engine_running = true;   // false once the engine has stalled, until the starter restarts it
    double engine_torque_nm = 0.0;  // net crank torque, N·m
    int gear = 0;                   // -1 reverse, 0 neutral, 1..n
    double clutch_engagement = 0.0; // 0 open .. 1 closed
    std::vector<WheelState> wheels; // one per wheel, in the order above
    double distance_m = 0.0;        // path length travelled, m
    std::vector<CrushState> crush;  // one per crush zone; empty for a rigid body
    // Crash damage to the engine (VehicleSettings::damage): limp mode caps the throttle; a seized
    // engine has stopped and the starter cannot turn it until the car is repaired.
    bool engine_limp = false;
    bool engine_seized = false;
};

} // namespace vde
