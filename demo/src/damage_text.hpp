// The HUD's damage line (issue 13): each dented zone's depth, each bent, flat or broken wheel,
// and the engine's state, from the car's state. Empty for an undamaged car.
#pragma once

#include <string>

#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"

namespace drive {

std::string damage_text(const vde::VehicleSettings& car, const vde::VehicleState& state);

} // namespace drive
