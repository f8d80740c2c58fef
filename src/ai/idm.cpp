// The Intelligent Driver Model (Treiber, Hennecke & Helbing, Phys. Rev. E 62, 1805, 2000).
#include <algorithm>
#include <cmath>
#include <limits>

#include "vde/ai.hpp"

namespace vde {

double idm_acceleration(const IdmSettings& p, double v, double gap_m, double closing_m_s) {
    const double v_pos = std::max(0.0, v);
    const double free_road = 1.0 - std::pow(v_pos / p.desired_speed_m_s, p.exponent);
    if (!std::isfinite(gap_m)) return p.max_accel_m_s2 * free_road;
    const double desired =
        p.min_gap_m + std::max(0.0, v_pos * p.time_gap_s + v_pos * closing_m_s / (2.0 * std::sqrt(p.max_accel_m_s2 * p.comfortable_decel_m_s2)));
    // A gap at or below zero is a collision about to happen: the model's strongest answer.
    const double s = std::max(gap_m, 0.05);
    return p.max_accel_m_s2 * (free_road - (desired / s) * (desired / s));
}

double idm_equilibrium_gap(const IdmSettings& p, double v) {
    const double r = 1.0 - std::pow(std::max(0.0, v) / p.desired_speed_m_s, p.exponent);
    if (r <= 0.0) return std::numeric_limits<double>::infinity();
    return (p.min_gap_m + std::max(0.0, v) * p.time_gap_s) / std::sqrt(r);
}

} // namespace vde
