#include "io/gameplay_file.hpp"

#include <string>

#include "core/assist_preset.hpp"
#include "core/stability_assist.hpp"

namespace vde::io {

namespace {
// preset = "arcade" | "simulation", or a blend from 0 (simulation) to 1 (arcade).
double preset_blend(TableReader& r) {
    if (r.node("preset").is_string()) return r.choice("preset", {"arcade", "simulation"}) == "arcade" ? 1.0 : 0.0;
    return r.number("preset", 0.0, 1.0, "\"arcade\", \"simulation\" or a blend (0 simulation .. 1 arcade)");
}

// The assists' keys, after the preset so that each overrides it.
void read_assists(TableReader& r, GameplaySettings& g) {
    auto set = [&](const char* key, double& field, double lo, double hi, const char* what) {
        if (auto v = r.optional_number(key, lo, hi, what)) field = *v;
    };
    set("steering_assist_speed_m_s", g.steering_assist_speed_m_s, 0.0, 100.0,
        "the speed of the half-way steering scale (m/s), or 0 for none");
    set("steering_assist_min_scale", g.steering_assist_min_scale, 0.1, 1.0, "a steering scale (dimensionless)");
    set("counter_steer_gain", g.counter_steer_gain, 0.0, 2.0, "a road-wheel angle per body slip angle (rad/rad)");
    set("stability_assist_gain_s_per_rad", g.stability_assist_gain_s_per_rad, 0.0, 100.0,
        "a brake share per yaw-rate error (s/rad)");
    set("drift_assist_max_slip_rad", g.drift_assist_max_slip_rad, 0.0, 1.5, "a body slip angle (rad)");
    set("drift_assist_torque_nm_per_rad", g.drift_assist_torque_nm_per_rad, 0.0, 1e7,
        "a yaw torque per radian of slip (N·m/rad)");
    set("air_control_pitch_torque_nm", g.air_control_pitch_torque_nm, 0.0, 1e6, "a pitch torque (N·m)");
    set("air_control_roll_torque_nm", g.air_control_roll_torque_nm, 0.0, 1e6, "a roll torque (N·m)");
    set("self_righting_torque_nm", g.self_righting_torque_nm, 0.0, 1e6, "a roll torque (N·m)");
    set("self_righting_max_speed_m_s", g.self_righting_max_speed_m_s, 0.1, 30.0, "a speed (m/s)");
}
} // namespace

GameplaySettings read_gameplay(TableReader& top, const VehicleSettings& vehicle) {
    GameplaySettings g;
    std::optional<TableReader> t = top.optional_table("gameplay");
    if (!t) return g;
    TableReader& r = *t;
    if (auto v = r.optional_number("engine_power_scale", 0.1, 10.0, "a torque scale (dimensionless)"))
        g.engine_power_scale = *v;
    if (auto v = r.optional_number("top_speed_limit_m_s", 0.0, 150.0, "a speed limit (m/s), or 0 for none")) {
        if (*v != 0.0 && *v < 1.0) r.fail("top_speed_limit_m_s", "expected 0 (no limit) or a limit of at least 1 m/s");
        g.top_speed_limit_m_s = *v;
    }
    if (auto v = r.optional_number("downforce_scale", 0.0, 10.0, "a downforce scale (dimensionless)"))
        g.downforce_scale = *v;
    if (r.has("axle_grip_scale")) {
        const std::size_t axle_count = vehicle.axles.size();
        g.axle_grip_scale = r.numbers("axle_grip_scale", 1, 0.1, 5.0, "a grip scale (dimensionless)");
        if (g.axle_grip_scale.size() != axle_count)
            r.fail("axle_grip_scale", "expected one scale per axle (" + std::to_string(axle_count) + "), got " +
                                          std::to_string(g.axle_grip_scale.size()));
    }
    if (r.has("preset"))
        core::apply_assist_preset(g, vehicle.body, preset_blend(r), core::reference_gravity_m_s2);
    read_assists(r, g);
    r.finish();
    return g;
}

} // namespace vde::io
