// The [[materials]], [[objects]] and [[scatter]] tables of a world file (docs/world-format.md).
#pragma once

#include "io/toml_reader.hpp"
#include "vde/world_settings.hpp"

namespace vde::io {

// Reads them from the file's top table into w.materials and w.objects (scatters drawn out).
// world_path resolves mesh paths relative to the file.
void read_world_objects(TableReader& top, const std::string& world_path, WorldSettings& w);

const char* shape_name(ObjectShape s);

} // namespace vde::io
