// A tyre's size designation, as moulded on its sidewall (ISO 4000-1 / ETRTO metric sizes, and the
// US "P-metric" of the Tire and Rim Association): "P245/45ZR17", "175/65 R15", "205/55R16 91V".
//
//     [P|LT|T] width "/" aspect [speed letter] [R|B|D|-] rim [load index and speed symbol]
//
// width is the section width in mm, aspect the section height as a percentage of it, rim the rim
// diameter in inches. The unloaded radius follows from the geometry alone:
//     R0 = rim · 25.4 mm / 2 + width · aspect / 100
// (the sidewall height added to the rim's radius; e.g. 175/65 R15: 190.5 + 113.75 = 304.25 mm).
// The load index and speed symbol after the rim do not change the size and are kept only as text.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vde::core {

struct TyreSize {
    double width_mm = 0.0;      // section width, mm
    double aspect_percent = 0.0; // section height / width, %
    double rim_in = 0.0;        // rim diameter, inches
    std::string service;        // load index and speed symbol ("91V"), or empty

    // Unloaded (free) radius from the designation, m.
    double unloaded_radius_m() const;
};

struct TyreSizeResult {
    std::optional<TyreSize> size;
    std::string error; // why the text is not a size designation, when size is empty
};

// Parses a designation. Never throws; a malformed string gives an error saying what was expected
// where (the loader adds the file, line and key).
TyreSizeResult parse_tyre_size(std::string_view text);

} // namespace vde::core
