// Pure-pursuit steering (R. C. Coulter, "Implementation of the Pure Pursuit Path Tracking
// Algorithm", CMU-RI-TR-92-01, 1992): the rear axle is steered onto the circle through the path
// point a look-ahead distance ahead, kappa = 2·sin(alpha)/l_d; the lock for that curvature is the
// kinematic atan(L·kappa), plus an integral trim on the yaw rate for the car's understeer.
#include <algorithm>
#include <cmath>

#include "vde/ai.hpp"

namespace vde {

namespace {
constexpr double pi = 3.14159265358979323846;
// The yaw loop learns only in real bends (radius under 300 m), where the curvature is well above
// the noise of the measured yaw rate, 1/m.
constexpr double min_learning_curvature = 1.0 / 300.0;
// The learnt gain on the kinematic lock stays within these, dimensionless.
constexpr double min_gain = 0.5;
constexpr double max_gain = 4.0;
}

double PurePursuit::steer(const DrivePath& path, const PathLocation& location, const VehicleState& state,
                          const VehicleLimits& limits, double dt_s) {
    const double speed = std::hypot(state.velocity.x, state.velocity.y);
    // Never shorter than a couple of wheelbases: pure pursuit closer than that oscillates.
    const double shortest = std::max(settings_.min_lookahead_m, settings_.min_lookahead_wheelbases * limits.wheelbase_m);
    const double lookahead = std::clamp(settings_.lookahead_time_s * speed, shortest, std::max(shortest, settings_.max_lookahead_m));
    const double yaw = vehicle_yaw(state);
    // The rear axle's point: location is where it lies on the path.
    const PlanePoint target = path.point_at(location.station_m + lookahead);
    // Rear-axle position from the path location (foot point plus offset along the normal).
    const PlanePoint foot = path.point_at(location.station_m);
    const PlanePoint rear{foot.x_m - location.offset_m * std::sin(location.heading_rad),
                          foot.y_m + location.offset_m * std::cos(location.heading_rad)};
    const double dx = target.x_m - rear.x_m, dy = target.y_m - rear.y_m;
    const double d = std::max(std::hypot(dx, dy), 1e-3);
    // The rear axle's direction of travel, not the body's heading: at a cornering car's sideslip
    // the two differ, and pure pursuit's circle is the one the axle travels on.
    double course = yaw;
    const double wz = state.angular_velocity.z, b = limits.cg_to_rear_axle_m;
    const double vrx = state.velocity.x + wz * b * std::sin(yaw), vry = state.velocity.y - wz * b * std::cos(yaw);
    if (state.forward_speed_m_s > 2.0 && std::hypot(vrx, vry) > 2.0) course = std::atan2(vry, vrx);
    const double alpha = std::remainder(std::atan2(dy, dx) - course, 2.0 * pi);
    // Pointing more than sideways at the target (a spun car): the tightest turn towards it.
    const double curvature = std::abs(alpha) > 0.5 * pi ? std::copysign(1.0 / std::max(limits.wheelbase_m, 0.5), alpha)
                                                         : 2.0 * std::sin(alpha) / d;
    // The lock for that curvature: kinematic, times what the yaw loop has learnt this car needs
    // beyond it (its understeer grows with the curvature at a speed, so it scales with the lock
    // and vanishes on a straight instead of lingering as an offset).
    const double kinematic = std::atan(limits.wheelbase_m * curvature);
    if (state.forward_speed_m_s > 2.0 && std::abs(alpha) < 0.5 * pi && std::abs(curvature) > min_learning_curvature) {
        const double actual = state.angular_velocity.z / state.forward_speed_m_s;
        gain_ += settings_.yaw_trim_rate_per_s * dt_s * (curvature - actual) / curvature;
        gain_ = std::clamp(gain_, min_gain, max_gain);
    }
    const double angle = kinematic * gain_;
    return std::clamp(angle / limits.lock_rad, -1.0, 1.0);
}

} // namespace vde
