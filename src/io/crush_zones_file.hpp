// The optional [[crush_zones]] of a vehicle file (vde::CrushZoneSettings, issue 13).
#pragma once

#include <string>
#include <vector>

#include "io/toml_reader.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::io {

// Reads them if the file has any (none: a rigid body).
std::vector<CrushZoneSettings> read_crush_zones(TableReader& top);

// The rules for zones built in code too; file is for the error.
void check_crush_zones(const VehicleSettings& v, const std::string& file);

} // namespace vde::io
