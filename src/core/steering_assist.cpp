#include "core/steering_assist.hpp"

#include <algorithm>
#include <cmath>

namespace vde::core {

double assist_fade(double speed_m_s) {
    return std::clamp((std::abs(speed_m_s) - assist_min_speed_m_s) / assist_fade_m_s, 0.0, 1.0);
}

double body_slip_angle_rad(const BodySample& b) {
    if (b.forward_speed_m_s == 0.0 && b.lateral_speed_m_s == 0.0) return 0.0;
    return std::atan2(b.lateral_speed_m_s, std::abs(b.forward_speed_m_s));
}

SteeringAssist::SteeringAssist(const VehicleSettings& s, const TyreModel& rear_tyre)
    : speed_m_s_(s.gameplay.steering_assist_speed_m_s), min_scale_(s.gameplay.steering_assist_min_scale),
      gain_(s.gameplay.counter_steer_gain), lock_rad_(s.steering.lock_angle_rad),
      cg_to_rear_m_(s.body.cg_position_m.x - s.rear_axle().position_x_m),
      rear_peak_slip_rad_(rear_tyre.peak_slip_angle_rad()) {}

double SteeringAssist::rear_slip_angle_rad(const BodySample& b) const {
    const double vy = b.lateral_speed_m_s - cg_to_rear_m_ * b.angular_velocity_rad_s.z;
    if (b.forward_speed_m_s == 0.0 && vy == 0.0) return 0.0;
    return std::atan2(vy, std::abs(b.forward_speed_m_s));
}

double SteeringAssist::ratio_scale(double speed_m_s) const {
    if (!(speed_m_s_ > 0.0)) return 1.0;
    const double v0 = speed_m_s_ * speed_m_s_;
    return min_scale_ + (1.0 - min_scale_) * v0 / (v0 + speed_m_s * speed_m_s);
}

double SteeringAssist::scaled_command(double command, const BodySample& body) const {
    return command * ratio_scale(body.forward_speed_m_s);
}

double SteeringAssist::command(double command, const BodySample& body) const {
    double c = scaled_command(command, body);
    // Within its peak the rear axle holds the car in a corner; past it the tail slides out, and the
    // slide's share of the angle is what a driver catches with opposite lock (α_r < 0 when the tail
    // slides right, in a left turn: steer right).
    if (gain_ > 0.0 && lock_rad_ > 0.0) {
        const double a = rear_slip_angle_rad(body);
        const double slide = a - std::clamp(a, -rear_peak_slip_rad_, rear_peak_slip_rad_);
        c += assist_fade(body.forward_speed_m_s) * gain_ * slide / lock_rad_;
    }
    return std::clamp(c, -1.0, 1.0);
}

} // namespace vde::core
