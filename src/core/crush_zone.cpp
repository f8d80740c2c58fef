#include "core/crush_zone.hpp"

#include <algorithm>

namespace vde::core {

double CrushZone::force_at(double c) const {
    c = std::min(c, s_.max_crush_m);
    // A previous crash has pushed the face in: the body is not touched until past that.
    if (c <= residual_) return 0.0;
    if (c >= deepest_) return loading_force(c);
    // Elastic unloading (and reloading) along the rebound line through the deepest point.
    return std::max(0.0, loading_force(deepest_) - s_.width_m * s_.rebound_b_n_per_m2 * (deepest_ - c));
}

double CrushZone::force(double c) {
    c = std::min(c, s_.max_crush_m);
    const double f = force_at(c);
    if (c > residual_ && c >= deepest_) {
        deepest_ = c;
        // Unloading from here would end where the rebound line from this force meets zero.
        residual_ = std::max(0.0, deepest_ - loading_force(deepest_) / (s_.width_m * s_.rebound_b_n_per_m2));
    }
    return f;
}

} // namespace vde::core
