#include "core/surface_map.hpp"

#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>

#include <stb_image.h>

#include "core/height_grid.hpp"
#include "core/regular_file.hpp"

namespace vde::core {

namespace {
std::string hex_colour(unsigned r, unsigned g, unsigned b) {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", r & 0xFFu, g & 0xFFu, b & 0xFFu);
    return s;
}
} // namespace

SurfaceIndexImage load_surface_map(const SurfaceMap& map) {
    static constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const std::string file = read_regular_file(map.image, max_png_file_bytes);
    if (file.size() < 8 || std::memcmp(file.data(), png_signature, 8) != 0) throw std::runtime_error("not a PNG file");
    const auto* bytes = reinterpret_cast<const stbi_uc*>(file.data());
    const int length = static_cast<int>(file.size()); // fits: max_png_file_bytes < INT_MAX
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, length, &w, &h, &channels)) {
        const char* why = stbi_failure_reason();
        throw std::runtime_error(std::string("unreadable PNG (") + (why ? why : "unknown reason") + ")");
    }
    if (w != map.width_px || h != map.height_px)
        throw std::runtime_error("the image is " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixels, but the map says width_px = " + std::to_string(map.width_px) +
                                 " and height_px = " + std::to_string(map.height_px));
    if (w > max_surface_map_pixels_per_side || h > max_surface_map_pixels_per_side)
        throw std::runtime_error("the image is " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixels; at most " + std::to_string(max_surface_map_pixels_per_side) +
                                 " on a side");
    int n = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes, length, &w, &h, &n, 3), stbi_image_free);
    if (!data) {
        const char* why = stbi_failure_reason();
        throw std::runtime_error(std::string("cannot decode the PNG (") + (why ? why : "unknown reason") + ")");
    }
    std::map<std::uint32_t, int> table;
    for (const SurfaceColour& c : map.colours)
        table[(std::uint32_t{c.red} << 16) | (std::uint32_t{c.green} << 8) | c.blue] = c.surface;
    SurfaceIndexImage out;
    out.width = w;
    out.height = h;
    out.surface.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    // Runs of one colour are the rule, so the last colour's index is kept.
    std::uint32_t last_key = 0xFFFFFFFFu;
    int last_index = -1;
    for (std::size_t k = 0; k < out.surface.size(); ++k) {
        const stbi_uc* p = data.get() + 3 * k;
        const std::uint32_t key = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
        if (key != last_key) {
            auto it = table.find(key);
            if (it == table.end())
                throw std::runtime_error("pixel (column " + std::to_string(k % static_cast<std::size_t>(w)) + ", row " +
                                         std::to_string(k / static_cast<std::size_t>(w)) + ") is " +
                                         hex_colour(p[0], p[1], p[2]) +
                                         ", a colour surface_map.colours does not list");
            last_key = key;
            last_index = it->second;
        }
        out.surface[k] = static_cast<std::int16_t>(last_index);
    }
    return out;
}

} // namespace vde::core
