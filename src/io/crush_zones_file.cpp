#include "io/crush_zones_file.hpp"

#include <cmath>
#include <sstream>

#include "vde/errors.hpp"

namespace vde::io {

namespace {

struct Range {
    double lo, hi;
    const char* what;
};
constexpr Range a_range{0.0, 1e6, "Campbell A, force per unit width, N/m"};
constexpr Range b_range{1e3, 1e8, "Campbell B, force per unit width per metre of crush, N/m²"};
constexpr Range rebound_range{1e3, 1e10, "unloading stiffness per unit width, N/m²"};
constexpr Range width_range{0.1, 20.0, "the zone's face width, m"};
constexpr Range depth_range{0.01, 3.0, "the crushable depth, m"};

const char* const side_names[] = {"front", "rear", "left", "right", "roof"};

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

std::vector<CrushZoneSettings> read_crush_zones(TableReader& top) {
    std::vector<CrushZoneSettings> out;
    if (!top.has("crush_zones")) return out;
    for (TableReader& t : top.tables("crush_zones")) {
        CrushZoneSettings z;
        const std::string side = t.choice("side", {"front", "rear", "left", "right", "roof"});
        for (int k = 0; k < 5; ++k)
            if (side == side_names[k]) z.side = static_cast<CrushSide>(k);
        for (const CrushZoneSettings& o : out)
            if (o.side == z.side) t.fail("side", "a second \"" + side + "\" zone: each side has at most one");
        z.a_n_per_m = t.number("a_n_per_m", a_range.lo, a_range.hi, a_range.what);
        z.b_n_per_m2 = t.number("b_n_per_m2", b_range.lo, b_range.hi, b_range.what);
        z.rebound_b_n_per_m2 = t.number("rebound_b_n_per_m2", rebound_range.lo, rebound_range.hi, rebound_range.what);
        if (z.rebound_b_n_per_m2 < z.b_n_per_m2)
            t.fail("rebound_b_n_per_m2", "expected at least b_n_per_m2 (" + num(z.b_n_per_m2) +
                                             "): a structure springs back more steeply than it crushes");
        z.width_m = t.number("width_m", width_range.lo, width_range.hi, width_range.what);
        z.max_crush_m = t.number("max_crush_m", depth_range.lo, depth_range.hi, depth_range.what);
        t.finish();
        out.push_back(z);
    }
    return out;
}

void check_crush_zones(const VehicleSettings& v, const std::string& file, double step_s) {
    for (std::size_t k = 0; k < v.crush_zones.size(); ++k) {
        const CrushZoneSettings& z = v.crush_zones[k];
        const std::string key = "crush_zones[" + std::to_string(k + 1) + "].";
        auto range = [&](const char* name, double x, const Range& r) {
            if (!(x >= r.lo && x <= r.hi))
                throw FileError(file, 0, key + name,
                                "value " + num(x) + " is out of range: expected " + r.what + " in [" + num(r.lo) +
                                    ", " + num(r.hi) + "]");
        };
        if (static_cast<int>(z.side) < 0 || static_cast<int>(z.side) > 4)
            throw FileError(file, 0, key + "side", "unknown side");
        range("a_n_per_m", z.a_n_per_m, a_range);
        range("b_n_per_m2", z.b_n_per_m2, b_range);
        range("rebound_b_n_per_m2", z.rebound_b_n_per_m2, rebound_range);
        range("width_m", z.width_m, width_range);
        range("max_crush_m", z.max_crush_m, depth_range);
        if (z.rebound_b_n_per_m2 < z.b_n_per_m2)
            throw FileError(file, 0, key + "rebound_b_n_per_m2", "expected at least b_n_per_m2");
        for (std::size_t j = 0; j < k; ++j)
            if (v.crush_zones[j].side == z.side)
                throw FileError(file, 0, key + "side", "a second zone on the same side: each side has at most one");
        // The unloading spring k = w·rebound_b acts on the whole car as an explicit force: with
        // ω = sqrt(k/m), a step h is stable for ωh < 2; keep ωh under 1 for accuracy.
        const double k_unload = z.width_m * z.rebound_b_n_per_m2;
        const double omega_h = std::sqrt(k_unload / v.body.curb_mass_kg) * step_s;
        if (!(omega_h < 1.0))
            throw FileError(file, 0, key + "rebound_b_n_per_m2",
                            "too stiff for a " + num(step_s * 1000.0) + " ms step on a " + num(v.body.curb_mass_kg) +
                                " kg car: sqrt(width·rebound_b / mass)·step = " + num(omega_h) +
                                " (expected below 1); use a softer rebound or a shorter step");
    }
}

} // namespace vde::io
