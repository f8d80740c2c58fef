// The HUD's assists line (issue 10): the car's gameplay preset, every assist its [gameplay] table
// has on, and which of them act at this moment. The library reports no assist activity, so
// "acting" is read off the state by each assist's own rule (docs/vehicle-format.md#gameplay)
// where the state tells it; the stability assist and counter-steer help act on things the state
// does not carry (brake requests, the tyres' peak) and are only ever shown as on.
#pragma once

#include <string>
#include <vector>

#include "vde/driver_inputs.hpp"
#include "vde/vehicle_settings.hpp"
#include "vde/vehicle_state.hpp"

namespace drive {

struct AssistStatus {
    std::string name;    // "steering", "stability", "drift", "air control", "self-righting", "limiter", ...
    bool acting = false; // acting now, as far as the state shows
};

// Every assist that is on for this car, in a fixed order.
std::vector<AssistStatus> assist_status(const vde::GameplaySettings& gameplay, const vde::VehicleState& state,
                                        const vde::DriverInputs& inputs);

// "arcade", "simulation" or "preset 0.50".
std::string preset_name(double blend);

// "ARCADE (X)   on: steering, stability, ...   acting: drift" or "SIMULATION (X)   no assists".
std::string assist_text(const vde::GameplaySettings& gameplay, const vde::VehicleState& state,
                        const vde::DriverInputs& inputs);

} // namespace drive
