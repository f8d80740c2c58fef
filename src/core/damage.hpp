// Crash damage that matters to driving (VehicleSettings::damage, issue 13): what hits to the
// wheels and the front zone's permanent crush have done to the suspension, the tyres, the
// steering and the engine, and what that asks of the vehicle core each step. ODE-free: a model
// reports each wheel's impulse from anything but the road, and the front zone's crush.
#pragma once

#include <vector>

#include "core/wheel_list.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::core {

struct WheelDamage {
    double toe_rad = 0.0;    // positive: the wheel's front turned left, rad
    double camber_rad = 0.0; // positive: its top leaning left, rad
    bool steering_broken = false;
    bool flat = false;
};

class Damage {
public:
    Damage(const VehicleSettings& settings, const std::vector<WheelInfo>& wheels);

    // This step's impulse on wheel i from objects or other cars, vehicle frame, N·s. Steps of
    // touching in a row are one hit.
    void wheel_impulse(int wheel, const Vec3& impulse_n_s);
    // After every step: a wheel that took nothing this step ends its hit; the front zone's
    // permanent crush (m, 0 without a front zone) sets the engine's state.
    void end_step(double front_residual_crush_m);
    void repair();
    // Carries a crash over to a rebuilt car of the same settings (teleport, reset).
    void continue_from(const Damage& old);

    const WheelDamage& wheel(int i) const { return wheels_[static_cast<std::size_t>(i)]; }
    // The road-wheel angle the bend adds: the toe, plus the camber's thrust as an equivalent toe, rad.
    double steer_offset_rad(int i) const;
    double grip_scale(int i) const;              // friction × this, dimensionless
    double extra_rolling_resistance(int i) const; // Crr added, dimensionless
    double radius_loss_m(int i) const;           // the tyre rolls this much lower, m
    bool engine_limp() const { return limp_; }
    bool engine_seized() const { return seized_; }
    // The most throttle the engine takes, 0..1.
    double throttle_cap() const { return limp_ ? s_->engine_limp_throttle : 1.0; }
    bool any() const { return any_; }

private:
    struct Hit {
        Vec3 impulse;  // sum over the hit, vehicle frame, N·s
        bool this_step = false;
        double peak_n_s = 0.0;    // the largest |ΣJ| past the bend threshold so far, N·s (0: none yet)
        double toe_before_rad = 0.0, camber_before_rad = 0.0; // the bend before this hit
    };
    void judge(int wheel);

    const DamageSettings* s_;
    std::vector<WheelInfo> info_;
    std::vector<bool> steered_;
    std::vector<Hit> hits_;
    std::vector<WheelDamage> wheels_;
    bool limp_ = false;
    bool seized_ = false;
    bool any_ = false;
};

} // namespace vde::core
