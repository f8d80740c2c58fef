#include "core/drift_assist.hpp"

#include <algorithm>

#include "core/steering_assist.hpp"

namespace vde::core {

double DriftAssist::yaw_torque_nm(const BodySample& body) const {
    if (!active()) return 0.0;
    // β < 0 is a car pointing left of its travel: a negative (rightward) torque turns it back.
    const double beta = body_slip_angle_rad(body);
    const double excess = beta - std::clamp(beta, -max_slip_rad_, max_slip_rad_);
    return assist_fade(body.forward_speed_m_s) * torque_nm_per_rad_ * excess;
}

} // namespace vde::core
