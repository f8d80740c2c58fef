#include "core/stability_assist.hpp"

#include <algorithm>
#include <cmath>

#include "core/static_loads.hpp"
#include "core/steering_assist.hpp"

namespace vde::core {

StabilityAssist::StabilityAssist(const VehicleSettings& s, const std::vector<WheelInfo>& wheels,
                                 const std::vector<std::unique_ptr<TyreModel>>& tyres)
    : wheels_(&wheels), gain_(s.gameplay.stability_assist_gain_s_per_rad), wheelbase_m_(s.wheelbase_m()),
      rear_axle_(static_cast<int>(s.axles.size()) - 1) {
    if (!active()) return;
    const AxleLoads loads = static_axle_loads(s, reference_gravity_m_s2);
    std::vector<double> stiffness(s.axles.size(), 0.0);
    double mu = 0.0;
    for (std::size_t i = 0; i < wheels.size(); ++i) {
        const int a = wheels[i].axle;
        const double load = loads.total_n[static_cast<std::size_t>(a)] / s.axles[static_cast<std::size_t>(a)].wheel_count;
        stiffness[static_cast<std::size_t>(a)] += tyres[i]->cornering_stiffness(load);
        mu += tyres[i]->peak_friction(load).lateral;
    }
    mu_ = mu / static_cast<double>(wheels.size());
    const auto f = static_cast<std::size_t>(front_axle_), r = static_cast<std::size_t>(rear_axle_);
    k_us_ = (loads.total_n[f] / stiffness[f] - loads.total_n[r] / stiffness[r]) / reference_gravity_m_s2;
}

double StabilityAssist::reference_yaw_rate(double v, double delta, double grip) const {
    const double cap = grip * mu_ * reference_gravity_m_s2 / std::max(std::abs(v), assist_min_speed_m_s);
    const double den = wheelbase_m_ + k_us_ * v * v;
    // Past an oversteering car's critical speed the linear model has no steady turn: the grip cap holds.
    const double r = den > 0.0 ? v * delta / den : std::copysign(cap, v * delta);
    return std::clamp(r, -cap, cap);
}

double StabilityAssist::add_brakes(const BodySample& body, double delta, std::span<const double> grip,
                                   const Brakes& brakes, std::span<double> brake_nm) const {
    double mean_grip = 0.0;
    for (double g : grip) mean_grip += g;
    mean_grip /= static_cast<double>(grip.size());
    const double v = body.forward_speed_m_s;
    const double ref = reference_yaw_rate(v, delta, mean_grip);
    const double fade = v > 0.0 ? assist_fade(v) : 0.0; // forward only: reversing has no reference here
    if (fade == 0.0) return ref;
    const double error = body.angular_velocity_rad_s.z - ref;
    const double share = fade * std::min(1.0, gain_ * std::abs(error));
    if (share == 0.0) return ref;
    // A brake force at y pushes −F·x there, a yaw moment +F·y: braking a left wheel yaws left.
    const int side = error > 0.0 ? -1 : 1;
    const bool oversteer = error * ref >= 0.0; // turning faster than asked, or any yaw when none is asked
    const int axle = oversteer ? front_axle_ : rear_axle_;
    for (std::size_t i = 0; i < wheels_->size(); ++i) {
        const WheelInfo& w = (*wheels_)[i];
        if (w.axle == axle && w.side == side) brake_nm[i] += share * brakes.full_pedal_nm(static_cast<int>(i));
    }
    return ref;
}

} // namespace vde::core
