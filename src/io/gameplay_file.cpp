#include "io/gameplay_file.hpp"

#include <string>

#include "core/assist_preset.hpp"
#include "core/gameplay.hpp"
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
    for (const core::AssistKey& k : core::assist_keys())
        if (auto v = r.optional_number(k.name, k.lo, k.hi, k.what)) g.*k.field = *v;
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
