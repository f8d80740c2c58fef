// The speed plan along a path: the cornering limit sqrt(f·a_lim/|kappa|) at every sample (a_lim the
// vehicle's own lateral limit, lateral_limit.cpp; over a crest or in a dip scaled by the load the
// road's vertical curvature leaves, when the path has heights), a
// forward pass for the acceleration the friction circle leaves out of a bend, then braking points
// by a backward pass at the planned deceleration (a closed path twice round each, so the corner
// after the start line brakes the end of the lap).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

SpeedProfile::SpeedProfile(const DrivePath& path, const VehicleLimits& limits, const SpeedProfileSettings& settings)
    : length_m_(path.length_m()), closed_(path.closed()) {
    if (!(settings.limit_fraction > 0.0 && settings.limit_fraction <= 1.0))
        throw std::invalid_argument("SpeedProfile: limit_fraction must be in (0, 1]");
    if (!(settings.braking_fraction > 0.0 && settings.braking_fraction <= 1.0))
        throw std::invalid_argument("SpeedProfile: braking_fraction must be in (0, 1]");
    const std::size_t m = path.samples().size();
    double vmax = settings.max_speed_m_s;
    if (limits.top_speed_m_s > 0.0) vmax = std::min(vmax, limits.top_speed_m_s);
    const double lateral = settings.limit_fraction * limits.lateral_limit_m_s2;
    const double braking = settings.braking_fraction * limits.lateral_limit_m_s2;
    const double g = limits.gravity_m_s2;
    corner_m_s_.resize(m);
    stations_m_.resize(m);
    // The share of the car's weight the road leaves on its tyres at speed v: cos θ of the grade
    // plus v²·κv/g, κv the vertical curvature (below 1 over a crest, above it in a dip).
    std::vector<double> cos_grade(m, 1.0), vertical(m, 0.0);
    auto load_share = [&](std::size_t i, double v) { return std::max(0.0, cos_grade[i] + v * v * vertical[i] / g); };
    for (std::size_t i = 0; i < m; ++i) {
        stations_m_[i] = path.sample_station_m(i);
        const double k = std::abs(path.curvature_at(stations_m_[i]));
        const double grade = path.grade_at(stations_m_[i]);
        cos_grade[i] = 1.0 / std::sqrt(1.0 + grade * grade);
        vertical[i] = path.vertical_curvature_at(stations_m_[i]) * cos_grade[i] * cos_grade[i] * cos_grade[i];
        // v²·|κ| <= f·a_lim·(cos θ + v²·κv/g): over a crest the lateral limit falls with the load.
        const double d = k - lateral * vertical[i] / g;
        double v = d > 1e-9 ? std::sqrt(lateral * cos_grade[i] / d) : vmax;
        // And over a crest the tyres keep at least 1 − f of the weight: v² <= f·g·cos θ / |κv|.
        if (vertical[i] < 0.0) v = std::min(v, std::sqrt(settings.limit_fraction * g * cos_grade[i] / -vertical[i]));
        corner_m_s_[i] = std::min(vmax, v);
    }
    speed_m_s_ = corner_m_s_;
    if (!closed_) speed_m_s_.back() = 0.0;
    const int rounds = closed_ ? 2 : 1;
    // Out of a bend the car accelerates only with the grip the cornering leaves (the friction
    // circle, at the same share of the limit): v(s + ds)² <= v(s)² + 2·a·ds,
    // a = f·sqrt(a_lim² - (v²·kappa)²).
    const double grip = limits.lateral_limit_m_s2;
    for (int r = 0; r < rounds; ++r)
        for (std::size_t n = 0; n < m; ++n) {
            std::size_t next = n + 1;
            double ds;
            if (next >= m) {
                if (!closed_) continue;
                next = 0;
                ds = length_m_ - stations_m_[n];
            } else {
                ds = stations_m_[next] - stations_m_[n];
            }
            const double v = speed_m_s_[n];
            const double lat = v * v * std::abs(path.curvature_at(stations_m_[n]));
            const double circle = grip * load_share(n, v);
            const double a = settings.limit_fraction * std::sqrt(std::max(0.0, circle * circle - lat * lat));
            speed_m_s_[next] = std::min(speed_m_s_[next], std::sqrt(v * v + 2.0 * a * ds));
        }
    for (int r = 0; r < rounds; ++r)
        for (std::size_t n = m; n-- > 0;) {
            std::size_t next = n + 1;
            double ds;
            if (next >= m) {
                if (!closed_) continue;
                next = 0;
                ds = length_m_ - stations_m_[n];
            } else {
                ds = stations_m_[next] - stations_m_[n];
            }
            const double b = braking * load_share(n, speed_m_s_[next]);
            speed_m_s_[n] = std::min(speed_m_s_[n], std::sqrt(speed_m_s_[next] * speed_m_s_[next] + 2.0 * b * ds));
        }
}

double SpeedProfile::interpolate(const std::vector<double>& v, double station_m) const {
    const std::size_t m = v.size();
    double s = station_m;
    if (closed_) {
        s = std::fmod(s, length_m_);
        if (s < 0.0) s += length_m_;
    } else {
        s = std::clamp(s, 0.0, length_m_);
    }
    auto it = std::upper_bound(stations_m_.begin(), stations_m_.end(), s);
    const std::size_t j = static_cast<std::size_t>(it - stations_m_.begin());
    const std::size_t i = j == 0 ? 0 : j - 1;
    if (j >= m) {
        if (!closed_) return v.back();
        const double f = (s - stations_m_[i]) / (length_m_ - stations_m_[i]);
        return v[i] + f * (v[0] - v[i]);
    }
    const double f = (s - stations_m_[i]) / (stations_m_[j] - stations_m_[i]);
    return v[i] + f * (v[j] - v[i]);
}

double SpeedProfile::speed_at(double station_m) const { return interpolate(speed_m_s_, station_m); }
double SpeedProfile::corner_speed_at(double station_m) const { return interpolate(corner_m_s_, station_m); }

} // namespace vde
