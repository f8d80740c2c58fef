// vde::TrafficDriver: keeps its lane by pure pursuit and its speed by the IDM. The model's
// acceleration is integrated into a reference speed that the speed loop tracks, so the car's own
// road load and gearing stay out of the model.
#include <algorithm>
#include <cmath>
#include <limits>

#include "vde/ai.hpp"

namespace vde {

TrafficDriver::TrafficDriver(DrivePath lane, const VehicleSettings& vehicle, const WorldSettings& world,
                             TrafficDriverSettings settings)
    : lane_(std::move(lane)), limits_(vehicle_limits(vehicle, world)), settings_(settings), steering_(settings.steering),
      pedals_(settings.pedals) {}

DriverInputs TrafficDriver::drive(const VehicleState& state, double dt_s, const std::vector<PathObstacle>& others) {
    const PlanePoint cg{state.position.x, state.position.y};
    location_ = located_ ? lane_.locate(cg, location_.sample) : lane_.locate(cg);
    located_ = true;
    const double yaw = vehicle_yaw(state);
    const PlanePoint rear{cg.x_m - limits_.cg_to_rear_axle_m * std::cos(yaw), cg.y_m - limits_.cg_to_rear_axle_m * std::sin(yaw)};
    const double steer = steering_.steer(lane_, lane_.locate(rear, location_.sample, 20.0), state, limits_, dt_s);

    const double v = std::max(0.0, state.forward_speed_m_s);
    leader_ = leader_ahead(lane_, location_, limits_.front_m, settings_.lane_half_width_m, others);
    accel_m_s2_ = idm_acceleration(settings_.idm, v, leader_.found ? leader_.gap_m : std::numeric_limits<double>::infinity(),
                                   leader_.found ? v - leader_.speed_m_s : 0.0);
    if (!started_) {
        reference_m_s_ = v;
        started_ = true;
    }
    // Integrated, but never far from what the car does, so a slow car does not wind it up.
    reference_m_s_ = std::clamp(reference_m_s_ + accel_m_s2_ * dt_s, std::max(0.0, v - 2.0), v + 2.0);
    double target = reference_m_s_;
    if (accel_m_s2_ < 0.0 && v < settings_.stop_hold_speed_m_s && leader_.found &&
        leader_.gap_m < settings_.idm.min_gap_m + 1.0)
        target = 0.0; // stopped behind the car ahead: hold the brake
    DriverInputs in = pedals_.pedals(target, v, std::max(0.0, -accel_m_s2_), dt_s);
    pedals_.limit_traction(in, state, limits_, dt_s);
    in.steering = steer;
    return in;
}

} // namespace vde
