// Pedals for a target speed: a PI loop on the throttle (the integral holds the throttle that
// balances the road load), the brake only when clearly too fast, with a feed-forward of the
// planned deceleration so braking points are met, and the brake held at a standstill.
#include <algorithm>
#include <cmath>

#include "vde/ai.hpp"

namespace vde {

DriverInputs SpeedControl::pedals(double target_m_s, double speed_m_s, double planned_decel_m_s2, double dt_s) {
    DriverInputs in;
    in.automatic = true;
    in.gear = 1; // drive: the gearbox picks the forward gear
    const double error = target_m_s - speed_m_s;
    if (target_m_s <= 0.0 && speed_m_s < 0.5) {
        // Stopped, or about to be: hold it on the brake.
        integral_ = 0.0;
        in.brake = 1.0;
        return in;
    }
    const double excess = -error - settings_.brake_dead_band_m_s;
    if (excess > 0.0) {
        in.brake = std::clamp(settings_.brake_per_m_s * excess + settings_.brake_feedforward_s2_per_m * std::max(0.0, planned_decel_m_s2),
                              0.0, 1.0);
        // Off the throttle while braking; the integral bleeds off so it does not surge afterwards.
        integral_ = std::max(0.0, integral_ - 0.5 * dt_s);
        return in;
    }
    integral_ = std::clamp(integral_ + settings_.throttle_integral_per_m * error * dt_s, 0.0, 1.0);
    in.throttle = std::clamp(integral_ + settings_.throttle_per_m_s * error, 0.0, 1.0);
    if (planned_decel_m_s2 > 0.0 && error < 0.0) {
        // Already at the plan where it brakes: the planned deceleration alone.
        in.brake = std::clamp(settings_.brake_feedforward_s2_per_m * planned_decel_m_s2, 0.0, 1.0);
        in.throttle = 0.0;
    }
    return in;
}

void SpeedControl::limit_traction(DriverInputs& in, const VehicleState& state, const VehicleLimits& limits, double dt_s) {
    double worst = 0.0; // how far past its peak the most-slipping driven wheel is, per peak
    for (const WheelState& w : state.wheels) {
        const std::size_t axle = static_cast<std::size_t>(w.axle);
        if (axle >= limits.drive_peak_slip.size() || limits.drive_peak_slip[axle] <= 0.0 || !w.in_contact) continue;
        worst = std::max(worst, w.slip_ratio / limits.drive_peak_slip[axle] - 1.0);
    }
    if (worst > 0.0) traction_ = std::max(0.0, traction_ - std::min(1.0, worst) * 10.0 * dt_s);
    else traction_ = std::min(1.0, traction_ + settings_.traction_recovery_per_s * dt_s);
    in.throttle *= traction_;
}

} // namespace vde
