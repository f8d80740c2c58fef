// The surface part of a world file: surfaces_file, [[surfaces]], [surface_map] with its
// [[surface_map.colours]], [[surface_polygons]], [[roads]] and [environment].base_surface
// (docs/world-format.md). Strict as the rest of the file: every key required unless said
// otherwise, unknown keys rejected, errors with the file, line and dotted key.
#pragma once

#include <string>

#include "io/toml_reader.hpp"
#include "vde/world_settings.hpp"

namespace vde::io {

// Reads the surface types (surfaces_file first, then the world's own [[surfaces]]; names unique),
// the surface map (its image decoded and checked against its stated size and colour table), the
// polygons and the roads into w. world_path: the world file, which relative paths start from.
// Call before [environment] (base_surface names a type) and before anything that names a
// surface (an object's surface).
void read_surfaces(TableReader& top, const std::string& world_path, WorldSettings& w);

// The index of the surface type named by t's string key, or a FileError at that key listing the
// names the world has.
int surface_index(TableReader& t, const std::string& key, const WorldSettings& w);

// [environment]: either base_surface (a type's name; friction_scale is then that type's
// grip_scale and may not be given as well) or friction_scale, as before surfaces existed.
void read_base_surface(TableReader& env, WorldSettings& w);

} // namespace vde::io
