#include "core/steering.hpp"

#include <algorithm>
#include <cmath>

namespace vde::core {

// Road-wheel gain at lock that still reaches the road-wheel lock δ_L at the steering-wheel lock θ_L,
// with the gain blending linearly from g_c at the centre over the transition θ_t:
//   δ_L = θ_t·(g_c + g_l)/2 + (θ_L − θ_t)·g_l   ⇒   g_l = (δ_L − θ_t·g_c/2) / (θ_L − θ_t/2).
// The file reader checks it comes out positive (core/steering.hpp's caller gets settings it checked).
double variable_ratio_gain_at_lock(double lock_rad, double wheel_lock_rad, double ratio_on_centre,
                                   double transition_rad) {
    return (lock_rad - 0.5 * transition_rad / ratio_on_centre) / (wheel_lock_rad - 0.5 * transition_rad);
}

Steering::Steering(const VehicleSettings& settings) : lock_rad_(settings.steering.lock_angle_rad) {
    for (const AxleSettings& a : settings.axles)
        axles_.push_back({a.position_x_m, a.wheel_count == 2 ? a.track_m : 0.0, a.wheel_count, a.steered,
                          a.steered ? a.steering_ratio : 0.0, settings.steering.ackermann});
    turn_centre_x_ = reference_turn_centre_x(axles_);
    const auto& col = settings.steering.column;
    if (col && col->ratio_on_centre > 0.0 && lock_rad_ > 0.0) {
        variable_ = true;
        wheel_lock_rad_ = col->steering_wheel_lock_rad;
        transition_rad_ = col->ratio_transition_rad;
        gain_centre_ = 1.0 / col->ratio_on_centre;
        gain_lock_ = variable_ratio_gain_at_lock(lock_rad_, wheel_lock_rad_, col->ratio_on_centre, transition_rad_);
    }
}

double Steering::ratio_shape(double command) const {
    if (!variable_) return command;
    const double c = std::min(1.0, std::abs(command));
    const double theta = c * wheel_lock_rad_;
    double delta;
    if (theta <= transition_rad_)
        delta = gain_centre_ * theta + (gain_lock_ - gain_centre_) * theta * theta / (2.0 * transition_rad_);
    else
        delta = 0.5 * transition_rad_ * (gain_centre_ + gain_lock_) + gain_lock_ * (theta - transition_rad_);
    return std::copysign(delta / lock_rad_, command);
}

double Steering::ratio_shape_slope(double command) const {
    if (!variable_) return 1.0;
    const double theta = std::min(1.0, std::abs(command)) * wheel_lock_rad_;
    const double gain = theta <= transition_rad_
                            ? gain_centre_ + (gain_lock_ - gain_centre_) * theta / transition_rad_
                            : gain_lock_;
    return gain * wheel_lock_rad_ / lock_rad_;
}

void Steering::angles(double command, std::span<double> angle_rad) const {
    steer_angles(input(), variable_ ? ratio_shape(command) : command, angle_rad);
}

double Steering::turning_radius_m(double command) const {
    return core::turning_radius_m(input(), variable_ ? ratio_shape(command) : command);
}

} // namespace vde::core
