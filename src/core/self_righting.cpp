#include "core/self_righting.hpp"

#include <cmath>

namespace vde::core {

double SelfRighting::roll_torque_nm(const BodySample& body, std::span<const double> load) const {
    if (!active()) return 0.0;
    const Vec3& up = body.up_in_body;
    if (up.z > std::cos(righting_tilt_rad)) return 0.0;
    // The whole speed, falling included: a car tumbling through the air or down a bank is left alone.
    const double speed = std::sqrt(body.forward_speed_m_s * body.forward_speed_m_s +
                                   body.lateral_speed_m_s * body.lateral_speed_m_s +
                                   body.normal_speed_m_s * body.normal_speed_m_s);
    if (speed >= max_speed_m_s_) return 0.0;
    std::size_t loaded = 0;
    for (double f : load) loaded += f > 0.0 ? 1 : 0;
    // Fewer than half: a car on a tilt table or on two wheels in a turn still stands on its own.
    if (2 * loaded >= load.size()) return 0.0;
    // A positive roll turns the body's z towards its −y: the right way when the world's up lies
    // on the body's right (up.y < 0).
    const double sign = up.y > 0.0 ? -1.0 : 1.0;
    if (sign * body.angular_velocity_rad_s.x >= righting_rate_rad_s) return 0.0;
    return sign * torque_nm_;
}

} // namespace vde::core
