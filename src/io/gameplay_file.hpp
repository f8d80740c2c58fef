// The optional [gameplay] table of a vehicle file (vde::GameplaySettings): every key optional,
// each range checked where it is read, so an error names the file, the line and the key.
#pragma once

#include "io/toml_reader.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::io {

// Reads top-level [gameplay] if the file has one (defaults otherwise). vehicle: the file's body
// and axles as read so far; axle_grip_scale must match the axles, and `preset` scales the assists
// by the body's mass, width and inertia.
GameplaySettings read_gameplay(TableReader& top, const VehicleSettings& vehicle);

} // namespace vde::io
