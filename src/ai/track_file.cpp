// vde::load_track: a track file (docs/ai.md) into a DrivePath.
//
//   name = "Oval"
//   width_m = 12.0
//   closed = true
//   points_m = [[0, 0], [100, 0], ...]      # centre line, m; or instead:
//   [oval]                                   # two straights joined by two half circles
//   straight_m = 200.0
//   radius_m = 60.0
#include <cmath>
#include <stdexcept>

#include "io/toml_reader.hpp"
#include "vde/ai.hpp"

namespace vde {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double max_coordinate_m = 1e6; // a track 1000 km across is not one

std::vector<PlanePoint> oval_points(double straight_m, double radius_m) {
    // Anticlockwise, evenly spaced about every 2 m with the four junctions among the points, so
    // the spline neither overshoots nor wobbles where the bends meet the straights.
    std::vector<PlanePoint> p;
    const int ns = straight_m > 0.0 ? std::max(1, static_cast<int>(std::ceil(straight_m / 2.0))) : 0;
    const int na = std::max(8, static_cast<int>(std::ceil(pi * radius_m / 2.0)));
    const double h = 0.5 * straight_m;
    for (int i = 0; i < ns; ++i) p.push_back({-h + straight_m * i / ns, -radius_m});
    for (int i = 0; i < na; ++i) {
        const double a = -0.5 * pi + pi * i / na;
        p.push_back({h + radius_m * std::cos(a), radius_m * std::sin(a)});
    }
    for (int i = 0; i < ns; ++i) p.push_back({h - straight_m * i / ns, radius_m});
    for (int i = 0; i < na; ++i) {
        const double a = 0.5 * pi + pi * i / na;
        p.push_back({-h + radius_m * std::cos(a), radius_m * std::sin(a)});
    }
    // Start the lap at the middle of the bottom straight.
    std::vector<PlanePoint> r;
    const std::size_t start = static_cast<std::size_t>(ns / 2);
    for (std::size_t k = 0; k < p.size(); ++k) r.push_back(p[(start + k) % p.size()]);
    return r;
}
} // namespace

DrivePath load_track(const std::string& path) {
    const toml::table root = io::parse_toml_file(path);
    io::TableReader t(root, path, "");
    (void)t.optional_string("name");
    const double width = t.number("width_m", 2.0, 100.0, "a track width in metres");
    const bool closed = t.boolean("closed");
    std::vector<PlanePoint> points;
    const bool has_points = t.has("points_m");
    const bool has_oval = t.has("oval");
    if (has_points == has_oval) t.fail(has_points ? "oval" : "points_m", "give either points_m or an [oval] table");
    if (has_oval) {
        io::TableReader o = t.table("oval");
        const double straight = o.number("straight_m", 0.0, 10000.0, "the straights' length in metres");
        const double radius = o.number("radius_m", 5.0, 5000.0, "the bends' centre-line radius in metres");
        o.finish();
        if (!closed) t.fail("closed", "an [oval] is a closed track: closed = true");
        points = oval_points(straight, radius);
    } else {
        const toml::node& node = t.node("points_m");
        const toml::array* arr = node.as_array();
        const int line = t.line_of("points_m");
        if (arr == nullptr) throw FileError(path, line, "points_m", "expected an array of [x, y] pairs, got " + io::type_name(node));
        for (std::size_t i = 0; i < arr->size(); ++i) {
            const toml::array* pair = (*arr)[i].as_array();
            const std::string key = "points_m[" + std::to_string(i) + "]";
            if (pair == nullptr || pair->size() != 2) throw FileError(path, line, key, "expected an [x, y] pair in metres");
            double xy[2];
            for (std::size_t k = 0; k < 2; ++k) {
                const auto v = (*pair)[k].value<double>();
                if (!v || !std::isfinite(*v) || std::abs(*v) > max_coordinate_m)
                    throw FileError(path, line, key, "expected two finite numbers within ±1e6 m");
                xy[k] = *v;
            }
            points.push_back({xy[0], xy[1]});
        }
        if (points.size() < (closed ? 3u : 2u))
            throw FileError(path, line, "points_m", closed ? "a closed track needs at least 3 points" : "a track needs at least 2 points");
    }
    t.finish();
    try {
        return DrivePath(points, width, closed, 1.0);
    } catch (const std::invalid_argument& e) {
        throw FileError(path, t.line_of(has_oval ? "oval" : "points_m"), has_oval ? "oval" : "points_m", e.what());
    }
}

} // namespace vde
