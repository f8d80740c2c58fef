#include "core/gameplay.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vde/errors.hpp"

namespace vde::core {

namespace {
class ScaledTyre final : public TyreModel {
public:
    ScaledTyre(std::unique_ptr<TyreModel> tyre, double scale) : tyre_(std::move(tyre)), s_(scale) {}

    FrictionLimits limits(double slip_ratio, double slip_angle_rad, double load_n) const override {
        return scaled(tyre_->limits(slip_ratio, slip_angle_rad, load_n));
    }
    FrictionLimits force_per_load(double slip_ratio, double slip_angle_rad, double load_n) const override {
        return scaled(tyre_->force_per_load(slip_ratio, slip_angle_rad, load_n));
    }
    double longitudinal_stiffness(double load_n) const override { return tyre_->longitudinal_stiffness(load_n); }
    double cornering_stiffness(double load_n) const override { return tyre_->cornering_stiffness(load_n); }
    double rolling_resistance(double speed_m_s) const override { return tyre_->rolling_resistance(speed_m_s); }
    double peak_slip_ratio() const override { return tyre_->peak_slip_ratio(); }
    double peak_slip_angle_rad() const override { return tyre_->peak_slip_angle_rad(); }
    FrictionLimits peak_friction(double load_n) const override { return scaled(tyre_->peak_friction(load_n)); }
    double aligning_moment(double slip_ratio, double slip_angle_rad, double load_n) const override {
        return s_ * tyre_->aligning_moment(slip_ratio, slip_angle_rad, load_n);
    }

private:
    FrictionLimits scaled(FrictionLimits f) const {
        f.longitudinal *= s_;
        f.lateral *= s_;
        return f;
    }
    std::unique_ptr<TyreModel> tyre_;
    double s_;
};

std::string num(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}
} // namespace

std::unique_ptr<TyreModel> scale_grip(std::unique_ptr<TyreModel> tyre, double scale) {
    if (scale == 1.0) return tyre;
    return std::make_unique<ScaledTyre>(std::move(tyre), scale);
}

double governed_throttle(double throttle, double road_speed_m_s, double limit_m_s) {
    if (!(limit_m_s > 0.0)) return throttle;
    return std::min(throttle, std::clamp((limit_m_s - road_speed_m_s) / governor_band_m_s, 0.0, 1.0));
}

std::span<const AssistKey> assist_keys() {
    static constexpr AssistKey keys[] = {
        {"steering_assist_speed_m_s", &GameplaySettings::steering_assist_speed_m_s, 0.0, 100.0,
         "the speed of the half-way steering scale (m/s), or 0 for none"},
        {"steering_assist_min_scale", &GameplaySettings::steering_assist_min_scale, 0.1, 1.0,
         "a steering scale (dimensionless)"},
        {"counter_steer_gain", &GameplaySettings::counter_steer_gain, 0.0, 2.0,
         "a road-wheel angle per body slip angle (rad/rad)"},
        {"stability_assist_gain_s_per_rad", &GameplaySettings::stability_assist_gain_s_per_rad, 0.0, 100.0,
         "a brake share per yaw-rate error (s/rad)"},
        {"drift_assist_max_slip_rad", &GameplaySettings::drift_assist_max_slip_rad, 0.0, 1.5, "a body slip angle (rad)"},
        {"drift_assist_torque_nm_per_rad", &GameplaySettings::drift_assist_torque_nm_per_rad, 0.0, 1e7,
         "a yaw torque per radian of slip (N·m/rad)"},
        {"air_control_pitch_torque_nm", &GameplaySettings::air_control_pitch_torque_nm, 0.0, 1e6, "a pitch torque (N·m)"},
        {"air_control_roll_torque_nm", &GameplaySettings::air_control_roll_torque_nm, 0.0, 1e6, "a roll torque (N·m)"},
        {"self_righting_torque_nm", &GameplaySettings::self_righting_torque_nm, 0.0, 1e6, "a roll torque (N·m)"},
        {"self_righting_max_speed_m_s", &GameplaySettings::self_righting_max_speed_m_s, 0.1, 30.0, "a speed (m/s)"},
    };
    return keys;
}

void check_gameplay(const VehicleSettings& s, const std::string& file) {
    const GameplaySettings& g = s.gameplay;
    auto range = [&](const std::string& key, double v, double lo, double hi, const char* what) {
        if (!(v >= lo && v <= hi))
            throw FileError(file, 0, "gameplay." + key,
                            "value " + num(v) + " is out of range: expected " + what + " in [" + num(lo) + ", " +
                                num(hi) + "]");
    };
    range("engine_power_scale", g.engine_power_scale, 0.1, 10.0, "a torque scale (dimensionless)");
    if (g.top_speed_limit_m_s != 0.0)
        range("top_speed_limit_m_s", g.top_speed_limit_m_s, 1.0, 150.0, "a speed limit (m/s), or 0 for none");
    range("downforce_scale", g.downforce_scale, 0.0, 10.0, "a downforce scale (dimensionless)");
    if (!g.axle_grip_scale.empty() && g.axle_grip_scale.size() != s.axles.size())
        throw FileError(file, 0, "gameplay.axle_grip_scale",
                        "expected one scale per axle (" + std::to_string(s.axles.size()) + "), got " +
                            std::to_string(g.axle_grip_scale.size()));
    for (double v : g.axle_grip_scale) range("axle_grip_scale", v, 0.1, 5.0, "a grip scale (dimensionless)");
    range("preset_blend", g.preset_blend, 0.0, 1.0, "a blend (0 simulation .. 1 arcade)");
    for (const AssistKey& k : assist_keys()) range(k.name, g.*k.field, k.lo, k.hi, k.what);
    // The clutch is sized against the engine's peak; a stronger engine must still fit through it.
    double peak = 0.0;
    for (const TorquePoint& p : s.engine.torque_curve) peak = std::max(peak, p.torque_nm);
    if (g.engine_power_scale * peak > s.transmission.clutch_max_torque_nm)
        throw FileError(file, 0, "gameplay.engine_power_scale",
                        "the scaled peak torque " + num(g.engine_power_scale * peak) +
                            " N·m exceeds transmission.clutch_max_torque_nm (" +
                            num(s.transmission.clutch_max_torque_nm) + " N·m): expected a scale of at most " +
                            num(s.transmission.clutch_max_torque_nm / peak) + " or a stronger clutch");
}

} // namespace vde::core
