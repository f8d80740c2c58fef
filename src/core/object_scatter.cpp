#include "core/object_scatter.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/object_shapes.hpp"

namespace vde::core {

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): tiny, fast and fully specified.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1): the top 53 bits.
    double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    double in(double lo, double hi) { return lo + (hi - lo) * unit(); }

private:
    std::uint64_t state_;
};

} // namespace

long long scatter_candidates(const ObjectScatter& s) {
    const double area_ha = (s.x_max_m - s.x_min_m) * (s.y_max_m - s.y_min_m) / 10000.0;
    return std::llround(std::max(0.0, area_ha * s.density_per_ha));
}

std::vector<WorldObject> scatter_objects(const ObjectScatter& s, const PlacementBlocked& blocked) {
    std::vector<WorldObject> out;
    SplitMix64 rng(s.seed);
    const long long n = scatter_candidates(s);
    for (long long k = 0; k < n; ++k) {
        // Every candidate draws the same five numbers whether it is kept or not.
        WorldObject o = s.prototype;
        o.x_m = rng.in(s.x_min_m, s.x_max_m);
        o.y_m = rng.in(s.y_min_m, s.y_max_m);
        o.yaw_rad = rng.in(-std::numbers::pi, std::numbers::pi);
        const double scale = rng.in(1.0 - s.size_jitter, 1.0 + s.size_jitter);
        const double stretch = rng.in(1.0 - s.size_jitter, 1.0 + s.size_jitter);
        o.size_x_m *= scale;
        o.size_y_m *= scale * stretch; // rocks and crates are not all the same proportions
        o.size_z_m *= scale;
        o.radius_m *= scale;
        o.height_m *= scale;
        o.crown_radius_m *= scale;
        const bool stretched = o.shape == ObjectShape::box || o.shape == ObjectShape::rock || o.shape == ObjectShape::ramp;
        o.mass_kg *= scale * scale * scale * (stretched ? stretch : 1.0); // the same density
        o.name.clear();
        const double r = footprint_radius(o);
        if (std::hypot(o.x_m, o.y_m) < s.keep_out_m + r) continue;
        if (blocked && blocked(o.x_m, o.y_m, r)) continue;
        out.push_back(o);
    }
    return out;
}

} // namespace vde::core
