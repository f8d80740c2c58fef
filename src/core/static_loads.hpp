// Static axle loads of a vehicle standing level at its design ride height, from its settings:
// the lever rule on two axles, the springs on three or more (core/axle_loads.hpp solves the
// rigid body on springs; each axle's rate is its wheels × wheel rate). A trailer stands coupled:
// its hitch is one more, rigid, support at the tow ball's height.
#pragma once

#include <vector>

#include "vde/vehicle_settings.hpp"

namespace vde::core {

struct AxleLoads {
    std::vector<double> sprung_n; // what each axle's springs carry, N
    std::vector<double> total_n;  // sprung plus the axle's own wheels: what its tyres carry, N
};

// gravity_m_s2: the world's g. Throws std::invalid_argument (from solve_axle_loads) when the CG
// lies outside the outermost axles or an axle's springs would have to pull.
AxleLoads static_axle_loads(const VehicleSettings& settings, double gravity_m_s2);

} // namespace vde::core
