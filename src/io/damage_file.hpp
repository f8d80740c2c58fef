// The optional [damage] table of a vehicle file (vde::DamageSettings, issue 13): every key
// optional, each range checked where it is read (file, line, key), and the same ranges and rules
// checked for settings built in code.
#pragma once

#include <string>

#include "io/toml_reader.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::io {

DamageSettings read_damage(TableReader& top);
// validate_vehicle's check of in-code settings; file names them in the error.
void check_damage(const DamageSettings& d, const std::string& file);

} // namespace vde::io
