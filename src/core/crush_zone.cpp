#include "core/crush_zone.hpp"

#include <algorithm>
#include <cmath>

namespace vde::core {

double CrushZone::force_at(double c, double w) const {
    c = std::min(c, s_.max_crush_m);
    // A previous crash has pushed the face in: the body is not touched until past that.
    if (c <= residual_) return 0.0;
    if (c >= deepest_) return w * loading_per_width(c);
    // Elastic unloading (and reloading) along the rebound line through the deepest point.
    return w * std::max(0.0, loading_per_width(deepest_) - s_.rebound_b_n_per_m2 * (deepest_ - c));
}

double CrushZone::force(double c, double w) {
    c = std::min(c, s_.max_crush_m);
    const double f = force_at(c, w);
    if (c > residual_ && c >= deepest_) {
        deepest_ = c;
        // Unloading from here would end where the rebound line from this force meets zero.
        residual_ = std::max(0.0, deepest_ - loading_per_width(deepest_) / s_.rebound_b_n_per_m2);
    }
    return f;
}

void CrushZone::absorb(double energy_j) {
    if (energy_j <= 0.0) return;
    // Energy per unit width on the loading line to the deepest crush so far, plus the new work:
    // solve A·c + B·c²/2 = e for c, in the form that does not cancel when B·e is small beside A².
    const double a = s_.a_n_per_m, b = s_.b_n_per_m2;
    const double e = a * deepest_ + 0.5 * b * deepest_ * deepest_ + energy_j / s_.width_m;
    const double c = 2.0 * e / (a + std::sqrt(a * a + 2.0 * b * e));
    force(c);
}

} // namespace vde::core
