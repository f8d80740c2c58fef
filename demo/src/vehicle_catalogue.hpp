// The cars to choose from (V, Shift+V, 1-9): every vehicle file in the folder of the one started
// with, but trailers, which cannot be driven on their own.
#pragma once

#include <string>
#include <vector>

#include "vde/vehicle_settings.hpp"

namespace drive {

// A vehicle the player can drive: one with an engine and a driven axle. A trailer has neither.
bool drivable(const vde::VehicleSettings& car);

// The *.toml files beside `vehicle_file`, sorted by name, leaving out the ones that load as
// trailers; always contains vehicle_file itself. A file that does not load stays listed, so
// choosing it says what is wrong with it.
std::vector<std::string> vehicle_catalogue(const std::string& vehicle_file);

// Where `file` is in the catalogue (the same file by path), or 0.
std::size_t catalogue_index(const std::vector<std::string>& catalogue, const std::string& file);

} // namespace drive
