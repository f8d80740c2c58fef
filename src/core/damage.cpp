#include "core/damage.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vde::core {

namespace {
constexpr double deg = std::numbers::pi / 180.0;
// A component of a hit's impulse below this share of |J| says nothing about its direction.
constexpr double direction_share = 0.05;
double length(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
} // namespace

Damage::Damage(const VehicleSettings& settings, const std::vector<WheelInfo>& wheels)
    : s_(&settings.damage), info_(wheels), hits_(wheels.size()), wheels_(wheels.size()) {
    for (const WheelInfo& w : wheels) steered_.push_back(settings.axles[static_cast<std::size_t>(w.axle)].steered);
}

void Damage::wheel_impulse(int wheel, const Vec3& j) {
    Hit& h = hits_[static_cast<std::size_t>(wheel)];
    h.impulse = {h.impulse.x + j.x, h.impulse.y + j.y, h.impulse.z + j.z};
    h.this_step = true;
    judge(wheel);
}

void Damage::judge(int i) {
    Hit& h = hits_[static_cast<std::size_t>(i)];
    WheelDamage& d = wheels_[static_cast<std::size_t>(i)];
    const double j = length(h.impulse);
    if (s_->tyre_puncture_impulse_n_s > 0.0 && j >= s_->tyre_puncture_impulse_n_s) d.flat = any_ = true;
    if (s_->steering_break_impulse_n_s > 0.0 && steered_[static_cast<std::size_t>(i)] &&
        j >= s_->steering_break_impulse_n_s)
        d.steering_broken = any_ = true;
    // A hit bends the wheel on from where it was before the hit by rate·(peak |ΣJ| − J0), in the
    // direction ΣJ had at its peak; a later, smaller hit does not straighten it.
    const double j0 = s_->wheel_bend_impulse_n_s;
    if (j0 <= 0.0 || j <= j0 || j <= h.peak_n_s) return;
    if (h.peak_n_s == 0.0) {
        h.toe_before_rad = d.toe_rad;
        h.camber_before_rad = d.camber_rad;
    }
    h.peak_n_s = j;
    any_ = true;
    // Which way from the hit's direction, not its contact points (which spread over the tread as
    // the collider likes): pushed back, the hub sets back and the wheel toes out; pushed forward,
    // it toes in. A push across at the tread (below the hub for anything a tyre strikes) moves
    // the wheel's foot with it and its top the other way; straight on, the top leans in.
    const double side = info_[static_cast<std::size_t>(i)].side;
    const double out = side != 0.0 ? side : 1.0;
    const double small = direction_share * j;
    const double toe_sign = h.impulse.x > small ? -out : out;
    const double camber_sign = std::abs(h.impulse.y) > small ? -std::copysign(1.0, h.impulse.y) : -side;
    const double beyond_kn_s = 1e-3 * (j - j0);
    const double max_toe = s_->max_toe_deg * deg, max_camber = s_->max_camber_deg * deg;
    d.toe_rad = std::clamp(h.toe_before_rad + toe_sign * s_->toe_deg_per_kn_s * deg * beyond_kn_s, -max_toe, max_toe);
    d.camber_rad = std::clamp(h.camber_before_rad + camber_sign * s_->camber_deg_per_kn_s * deg * beyond_kn_s,
                              -max_camber, max_camber);
}

void Damage::end_step(double front_residual_crush_m) {
    // Each hit bends on by its own impulse beyond the threshold, so the next one starts afresh.
    for (Hit& h : hits_) {
        if (!h.this_step) h = Hit{};
        h.this_step = false;
    }
    if (s_->engine_limp_crush_m > 0.0 && front_residual_crush_m >= s_->engine_limp_crush_m) limp_ = any_ = true;
    if (s_->engine_seize_crush_m > 0.0 && front_residual_crush_m >= s_->engine_seize_crush_m) seized_ = any_ = true;
}

void Damage::repair() {
    std::fill(hits_.begin(), hits_.end(), Hit{});
    std::fill(wheels_.begin(), wheels_.end(), WheelDamage{});
    limp_ = seized_ = any_ = false;
}

void Damage::continue_from(const Damage& old) {
    hits_ = old.hits_;
    wheels_ = old.wheels_;
    limp_ = old.limp_;
    seized_ = old.seized_;
    any_ = old.any_;
}

double Damage::steer_offset_rad(int i) const {
    const WheelDamage& d = wheels_[static_cast<std::size_t>(i)];
    return d.toe_rad + s_->camber_thrust_ratio * d.camber_rad;
}

double Damage::grip_scale(int i) const {
    return wheels_[static_cast<std::size_t>(i)].flat ? s_->flat_tyre_grip_scale : 1.0;
}

double Damage::extra_rolling_resistance(int i) const {
    return wheels_[static_cast<std::size_t>(i)].flat ? s_->flat_tyre_rolling_resistance : 0.0;
}

double Damage::radius_loss_m(int i) const {
    return wheels_[static_cast<std::size_t>(i)].flat ? s_->flat_tyre_radius_loss_m : 0.0;
}

} // namespace vde::core
