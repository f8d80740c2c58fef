// vde::PathFollower: pure pursuit on the path, speed from the path's curvature and the vehicle's
// grip, pedals from the speed loop, shifting by the automatic gearbox.
#include <algorithm>
#include <cmath>
#include <limits>

#include "vde/ai.hpp"

namespace vde {

PathFollower::PathFollower(DrivePath path, const VehicleSettings& vehicle, const WorldSettings& world,
                           PathFollowerSettings settings)
    : path_(std::move(path)), limits_(vehicle_limits(vehicle, world)), settings_(settings),
      profile_(path_, limits_, settings_.speed), steering_(settings_.steering), pedals_(settings_.pedals),
      gears_(vehicle, settings_.gears),
      cap_m_s_(std::numeric_limits<double>::infinity()) {}

void PathFollower::reset() {
    steering_.reset();
    pedals_.reset();
    gears_.reset();
    located_ = false;
}

namespace {
PlanePoint rear_axle(const VehicleState& s, const VehicleLimits& l) {
    const double yaw = vehicle_yaw(s);
    return {s.position.x - l.cg_to_rear_axle_m * std::cos(yaw), s.position.y - l.cg_to_rear_axle_m * std::sin(yaw)};
}
} // namespace

DriverInputs PathFollower::drive(const VehicleState& state, double dt_s) {
    const PlanePoint cg{state.position.x, state.position.y};
    location_ = located_ ? path_.locate(cg, location_.sample) : path_.locate(cg);
    located_ = true;
    // Pure pursuit steers the rear axle onto the path.
    const PlanePoint rear = rear_axle(state, limits_);
    const PathLocation rear_location = path_.locate(rear, location_.sample, 20.0);
    const double steer = steering_.steer(path_, rear_location, state, limits_, dt_s);

    const double v = std::max(0.0, state.forward_speed_m_s);
    const double preview = std::max(1.0, v * settings_.speed_preview_s);
    const double v_here = profile_.speed_at(location_.station_m + preview);
    const double v_next = profile_.speed_at(location_.station_m + 2.0 * preview);
    target_m_s_ = std::min(v_here, cap_m_s_);
    const double planned_decel = v_here > v_next ? (v_here * v_here - v_next * v_next) / (2.0 * preview) : 0.0;
    DriverInputs in = pedals_.pedals(target_m_s_, v, target_m_s_ < v_here ? 0.0 : planned_decel, dt_s);
    pedals_.limit_traction(in, state, limits_, dt_s);
    if (settings_.own_gear_choice) {
        in.automatic = false;
        in.gear = gears_.choose(state, dt_s);
    }
    in.steering = steer;
    return in;
}

} // namespace vde
