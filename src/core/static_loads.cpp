#include "core/static_loads.hpp"

#include <vector>

#include "core/axle_loads.hpp"

namespace vde::core {

namespace {
// A coupled trailer's hitch is one more support, on the tow ball: far stiffer than any spring,
// so it holds the nose at its height and the axles take the rest. On one axle the solve is then
// the lever rule between axle and hitch exactly, whatever this rate.
constexpr double hitch_support_rate_n_per_m = 1e12;
} // namespace

AxleLoads static_axle_loads(const VehicleSettings& s, double g) {
    std::vector<AxleSpring> springs;
    for (const AxleSettings& a : s.axles)
        springs.push_back({a.position_x_m, a.wheel_count * a.spring_rate_n_per_m, 0.0, a.wheel_count * a.wheel_mass_kg});
    if (s.hitch) springs.push_back({s.hitch->position_m.x, hitch_support_rate_n_per_m, 0.0, 0.0});
    const StaticAxleLoads solved = solve_axle_loads({s.body.curb_mass_kg, s.body.cg_position_m.x, g, springs});
    AxleLoads out;
    for (std::size_t i = 0; i < s.axles.size(); ++i) {
        out.sprung_n.push_back(solved.sprung_load_n[i]);
        out.total_n.push_back(solved.load_n[i]);
    }
    return out;
}

} // namespace vde::core
