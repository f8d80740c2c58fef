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

SteeringAssist::SteeringAssist(const GameplaySettings& g, double lock_rad)
    : speed_m_s_(g.steering_assist_speed_m_s), min_scale_(g.steering_assist_min_scale), gain_(g.counter_steer_gain),
      lock_rad_(lock_rad) {}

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
    // Steering the front wheels by β points them along the travel: their slip angle, which the
    // sliding rear leaves them, is what the driver would catch with opposite lock.
    if (gain_ > 0.0 && lock_rad_ > 0.0)
        c += assist_fade(body.forward_speed_m_s) * gain_ * body_slip_angle_rad(body) / lock_rad_;
    return std::clamp(c, -1.0, 1.0);
}

} // namespace vde::core
