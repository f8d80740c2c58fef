// A surface map image decoded to one surface index per pixel, without ODE. The image is a PNG of
// any colour type stb reads (RGB, RGBA with its alpha ignored, palette, grey); each pixel's
// colour must be one of the map's colour table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vde/surfaces.hpp"

namespace vde::core {

// The largest surface map, pixels on a side: 4096² is 16 Mi cells, 32 MiB as indices.
inline constexpr int max_surface_map_pixels_per_side = 4096;

struct SurfaceIndexImage {
    int width = 0, height = 0;
    std::vector<std::int16_t> surface; // row-major from the top row (north), an index into the world's surfaces
    int at(int column, int row) const {
        return surface[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column)];
    }
};

// Reads map.image (a regular file of at most max_png_file_bytes). Throws std::runtime_error with
// the reason: not a PNG, a size other than map.width_px × map.height_px, or a pixel whose colour
// the table does not list (the first such pixel, by column and row, and its colour).
SurfaceIndexImage load_surface_map(const SurfaceMap& map);

} // namespace vde::core
