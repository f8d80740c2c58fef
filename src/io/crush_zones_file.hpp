// The optional [[crush_zones]] of a vehicle file (vde::CrushZoneSettings, issue 13).
#pragma once

#include <string>
#include <vector>

#include "io/toml_reader.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::io {

// Reads them if the file has any (none: a rigid body).
std::vector<CrushZoneSettings> read_crush_zones(TableReader& top);

// The rules for zones built in code too; file is for the error. A zone's unloading line is an
// explicit force, so it must stay stable within one step of the given length on the car's mass.
void check_crush_zones(const VehicleSettings& v, const std::string& file, double step_s);

} // namespace vde::io
