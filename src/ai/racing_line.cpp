// A minimum-curvature racing line by iterative smoothing within the track: each point of the
// line sits on its centre-line sample's normal, at a lateral offset inside the corridor. Every
// pass moves each point sideways so that its curvature becomes the mean of its neighbours', then
// clamps it back inside the corridor: the relaxation of Rémi Coulom's K1999 robot for TORCS
// ("Reinforcement Learning Using Neural Networks, with Applications to Motor Control", PhD
// thesis, INPG 2002, appendix), which spreads each bend's curvature over the whole width.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

DrivePath racing_line(const DrivePath& track, const RacingLineSettings& settings) {
    if (!track.closed()) throw std::invalid_argument("racing_line: the track must be closed");
    const double half = 0.5 * track.width_m() - settings.edge_margin_m;
    if (!(half >= 0.0)) throw std::invalid_argument("racing_line: the edge margin leaves no room on this track");
    const std::size_t n = std::max<std::size_t>(8, static_cast<std::size_t>(std::lround(track.length_m() / settings.spacing_m)));
    std::vector<PlanePoint> centre(n);
    std::vector<double> nx(n), ny(n), d(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = track.length_m() * static_cast<double>(i) / static_cast<double>(n);
        centre[i] = track.point_at(s);
        const double h = track.heading_at(s);
        nx[i] = -std::sin(h);
        ny[i] = std::cos(h);
    }
    auto px = [&](std::size_t i) { return centre[i].x_m + d[i] * nx[i]; };
    auto py = [&](std::size_t i) { return centre[i].y_m + d[i] * ny[i]; };
    // Coarse to fine: the points every `step` samples first (so a bend's shape spreads over its
    // length in few passes), then the ones between them, interpolated and refined.
    std::size_t top = 1;
    while (top * 8 <= n) top *= 2;
    for (std::size_t step = top; step >= 1; step /= 2) {
        const std::size_t count = n / step;
        auto at = [&](std::size_t k) { return (k % count) * step; };
        for (int it = 0; it < settings.iterations; ++it) {
            for (std::size_t k = 0; k < count; ++k) {
                // The point where the line's fourth difference vanishes (the minimum of the summed
                // squared second differences, i.e. of the squared curvature, with its neighbours
                // held), projected on the point's normal and clamped into the corridor.
                const std::size_t i = at(k), a = at(k + count - 2), b = at(k + count - 1), c = at(k + 1), e = at(k + 2);
                const double tx = (-px(a) + 4.0 * px(b) + 4.0 * px(c) - px(e)) / 6.0;
                const double ty = (-py(a) + 4.0 * py(b) + 4.0 * py(c) - py(e)) / 6.0;
                d[i] = std::clamp((tx - centre[i].x_m) * nx[i] + (ty - centre[i].y_m) * ny[i], -half, half);
            }
        }
        // The samples between this level's points, linearly between them, for the next level.
        if (step > 1)
            for (std::size_t k = 0; k < count; ++k) {
                const std::size_t i = at(k), j = k + 1 < count ? at(k + 1) : n;
                const std::size_t end = std::min(j, n);
                for (std::size_t q = i + 1; q < end; ++q) {
                    const double f = static_cast<double>(q - i) / static_cast<double>(j - i);
                    d[q] = (1.0 - f) * d[i] + f * d[j % n];
                }
            }
        if (step == 1) break;
    }
    // The smoothed offsets spread each bend's turn, but they also pull the line inwards, where
    // the radius is smaller; between the centre line and the smoothed line, keep the blend that
    // is fastest at a constant lateral acceleration a: the lap time is the integral of
    // ds / sqrt(a / |kappa|), so the best blend has the least integral of sqrt(|kappa|) ds (with
    // |kappa| at least 1/2000 m, so long straights, where the car runs at its top speed anyway,
    // do not count).
    DrivePath best;
    double best_cost = 0.0;
    const std::vector<double> smoothed = d;
    for (int b = 0; b <= 10; ++b) {
        const double share = 0.1 * b;
        for (std::size_t i = 0; i < n; ++i) d[i] = share * smoothed[i];
        std::vector<PlanePoint> line(n);
        for (std::size_t i = 0; i < n; ++i) line[i] = {px(i), py(i)};
        DrivePath candidate(line, track.width_m(), true, 1.0);
        double cost = 0.0;
        const std::size_t m = candidate.samples().size();
        const double ds = candidate.length_m() / static_cast<double>(m);
        for (std::size_t k = 0; k < m; ++k)
            cost += std::sqrt(std::max(std::abs(candidate.curvature_at(candidate.sample_station_m(k))), 1.0 / 2000.0)) * ds;
        if (b == 0 || cost < best_cost) {
            best_cost = cost;
            best = std::move(candidate);
        }
    }
    return best;
}

} // namespace vde
