// vde::DrivePath: a centre line through points, as a Catmull-Rom spline resampled by arc length,
// with each sample's heading and curvature, and the nearest-point search.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

namespace {
constexpr double pi = 3.14159265358979323846;

// The nearest point to p of the segment from sample i to the next (the first, on a closed path's
// last segment): the segment a→a+e and the fraction f along it.
struct Foot {
    PlanePoint a;
    double ex = 0.0, ey = 0.0, len2 = 0.0, f = 0.0;
};
Foot foot_of(const std::vector<PlanePoint>& samples, PlanePoint p, std::size_t i) {
    const std::size_t j = i + 1 < samples.size() ? i + 1 : 0;
    Foot r;
    r.a = samples[i];
    r.ex = samples[j].x_m - r.a.x_m;
    r.ey = samples[j].y_m - r.a.y_m;
    r.len2 = r.ex * r.ex + r.ey * r.ey;
    r.f = r.len2 > 0.0 ? std::clamp(((p.x_m - r.a.x_m) * r.ex + (p.y_m - r.a.y_m) * r.ey) / r.len2, 0.0, 1.0) : 0.0;
    return r;
}

// The squared distance from p to that nearest point, m². The search runs this over every
// candidate segment, every step; only the nearest one needs its station, heading and side.
double distance2(const std::vector<PlanePoint>& samples, PlanePoint p, std::size_t i) {
    const Foot ft = foot_of(samples, p, i);
    const double dx = p.x_m - (ft.a.x_m + ft.f * ft.ex), dy = p.y_m - (ft.a.y_m + ft.f * ft.ey);
    return dx * dx + dy * dy;
}

PlanePoint catmull_rom(const PlanePoint& p0, const PlanePoint& p1, const PlanePoint& p2, const PlanePoint& p3, double t) {
    const double t2 = t * t, t3 = t2 * t;
    auto f = [&](double a, double b, double c, double d) {
        return 0.5 * ((2.0 * b) + (-a + c) * t + (2.0 * a - 5.0 * b + 4.0 * c - d) * t2 + (-a + 3.0 * b - 3.0 * c + d) * t3);
    };
    return {f(p0.x_m, p1.x_m, p2.x_m, p3.x_m), f(p0.y_m, p1.y_m, p2.y_m, p3.y_m)};
}

double distance(const PlanePoint& a, const PlanePoint& b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }
} // namespace

DrivePath::DrivePath(const std::vector<PlanePoint>& points, double width_m, bool closed, double spacing_m)
    : width_m_(width_m), spacing_m_(spacing_m), closed_(closed) {
    if (!(width_m > 0.0) || !std::isfinite(width_m)) throw std::invalid_argument("DrivePath: width_m must be finite and > 0");
    if (!(spacing_m >= 0.1 && spacing_m <= 50.0)) throw std::invalid_argument("DrivePath: spacing_m must be in [0.1, 50] m");
    const std::size_t n = points.size();
    if (n < (closed ? 3u : 2u))
        throw std::invalid_argument(closed ? "DrivePath: a closed path needs at least 3 points"
                                           : "DrivePath: an open path needs at least 2 points");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(points[i].x_m) || !std::isfinite(points[i].y_m))
            throw std::invalid_argument("DrivePath: point " + std::to_string(i) + " is not finite");
        const std::size_t j = i + 1 < n ? i + 1 : 0;
        if ((j != 0 || closed) && distance(points[i], points[j]) < 1e-6)
            throw std::invalid_argument("DrivePath: points " + std::to_string(i) + " and " + std::to_string(j) +
                                        " coincide");
    }
    // The spline through every point, densely: a few sub-points per wanted sample.
    auto at = [&](long k) -> const PlanePoint& {
        const long m = static_cast<long>(n);
        if (closed) return points[static_cast<std::size_t>(((k % m) + m) % m)];
        return points[static_cast<std::size_t>(std::clamp(k, 0L, m - 1))];
    };
    std::vector<PlanePoint> dense;
    const long segments = static_cast<long>(closed ? n : n - 1);
    for (long i = 0; i < segments; ++i) {
        const double len = distance(at(i), at(i + 1));
        const int sub = std::max(1, static_cast<int>(std::ceil(len / (0.25 * spacing_m))));
        for (int k = 0; k < sub; ++k)
            dense.push_back(catmull_rom(at(i - 1), at(i), at(i + 1), at(i + 2), static_cast<double>(k) / sub));
    }
    dense.push_back(closed ? points.front() : points.back());
    build(std::move(dense));
}

void DrivePath::build(std::vector<PlanePoint> dense) {
    std::vector<double> s(dense.size(), 0.0);
    for (std::size_t i = 1; i < dense.size(); ++i) s[i] = s[i - 1] + distance(dense[i - 1], dense[i]);
    length_m_ = s.back();
    if (!(length_m_ > 0.0)) throw std::invalid_argument("DrivePath: the path has no length");
    const std::size_t count = std::max<std::size_t>(closed_ ? 3 : 2, static_cast<std::size_t>(std::lround(length_m_ / spacing_m_)));
    const std::size_t total = closed_ ? count : count + 1;
    const double step = length_m_ / static_cast<double>(count);
    samples_.clear();
    stations_.clear();
    std::size_t j = 0;
    for (std::size_t k = 0; k < total; ++k) {
        const double sk = std::min(length_m_, step * static_cast<double>(k));
        while (j + 2 < dense.size() && s[j + 1] < sk) ++j;
        const double f = s[j + 1] > s[j] ? std::clamp((sk - s[j]) / (s[j + 1] - s[j]), 0.0, 1.0) : 0.0;
        samples_.push_back({dense[j].x_m + f * (dense[j + 1].x_m - dense[j].x_m), dense[j].y_m + f * (dense[j + 1].y_m - dense[j].y_m)});
        stations_.push_back(sk);
    }
    // Heading by central differences, curvature as the circle through three neighbours (signed).
    const std::size_t m = samples_.size();
    headings_.assign(m, 0.0);
    curvatures_.assign(m, 0.0);
    auto prev = [&](std::size_t i) { return i > 0 ? i - 1 : (closed_ ? m - 1 : 0); };
    auto next = [&](std::size_t i) { return i + 1 < m ? i + 1 : (closed_ ? 0 : m - 1); };
    for (std::size_t i = 0; i < m; ++i) {
        const PlanePoint a = samples_[prev(i)], b = samples_[i], c = samples_[next(i)];
        headings_[i] = std::atan2(c.y_m - a.y_m, c.x_m - a.x_m);
        const double cross = (b.x_m - a.x_m) * (c.y_m - b.y_m) - (b.y_m - a.y_m) * (c.x_m - b.x_m);
        const double d = distance(a, b) * distance(b, c) * distance(a, c);
        curvatures_[i] = d > 0.0 ? 2.0 * cross / d : 0.0;
    }
    // Heading interpolation asks for these on every search; std::remainder is dear.
    heading_steps_.assign(m, 0.0);
    longest_segment_m_ = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
        heading_steps_[i] = std::remainder(headings_[next(i)] - headings_[i], 2.0 * pi);
        if (closed_ || i + 1 < m) longest_segment_m_ = std::max(longest_segment_m_, distance(samples_[i], samples_[next(i)]));
    }
    if (!closed_ && m >= 3) {
        curvatures_.front() = curvatures_[1];
        curvatures_.back() = curvatures_[m - 2];
    }
    // A light [1 2 3 2 1]/9 filter over ±2 samples: the spline is only C1 at its points, so the
    // three-point curvature steps from one span to the next.
    if (m >= 5) {
        std::vector<double> k = curvatures_;
        const double w[5] = {1.0, 2.0, 3.0, 2.0, 1.0};
        for (std::size_t i = 0; i < m; ++i) {
            double sum = 0.0, weight = 0.0;
            for (int d = -2; d <= 2; ++d) {
                long j = static_cast<long>(i) + d;
                if (closed_) j = (j + static_cast<long>(m)) % static_cast<long>(m);
                else if (j < 0 || j >= static_cast<long>(m)) continue;
                sum += w[d + 2] * k[static_cast<std::size_t>(j)];
                weight += w[d + 2];
            }
            curvatures_[i] = sum / weight;
        }
    }
}

double DrivePath::wrap(double station_m) const {
    if (closed_) {
        double w = std::fmod(station_m, length_m_);
        if (w < 0.0) w += length_m_;
        return w >= length_m_ ? 0.0 : w;
    }
    return std::clamp(station_m, 0.0, length_m_);
}

namespace {
// The segment index and fraction for a station on samples spaced `step` apart.
struct Place {
    std::size_t i;
    std::size_t j;
    double f;
};
} // namespace

static Place place(const DrivePath& p, double s) {
    const std::size_t m = p.samples().size();
    const double w = p.wrap(s);
    const double step = p.closed() ? p.length_m() / static_cast<double>(m) : p.length_m() / static_cast<double>(m - 1);
    std::size_t i = std::min(static_cast<std::size_t>(w / step), p.closed() ? m - 1 : m - 2);
    const std::size_t j = i + 1 < m ? i + 1 : 0;
    const double f = std::clamp((w - p.sample_station_m(i)) / step, 0.0, 1.0);
    return {i, j, f};
}

PlanePoint DrivePath::point_at(double station_m) const {
    const Place q = place(*this, station_m);
    const PlanePoint a = samples_[q.i], b = samples_[q.j];
    return {a.x_m + q.f * (b.x_m - a.x_m), a.y_m + q.f * (b.y_m - a.y_m)};
}

double DrivePath::heading_at(double station_m) const {
    const Place q = place(*this, station_m);
    return headings_[q.i] + q.f * heading_steps_[q.i];
}

double DrivePath::curvature_at(double station_m) const {
    const Place q = place(*this, station_m);
    return curvatures_[q.i] + q.f * (curvatures_[q.j] - curvatures_[q.i]);
}

void DrivePath::set_heights(const std::vector<double>& heights_m) {
    const std::size_t m = samples_.size();
    if (heights_m.size() != m)
        throw std::invalid_argument("DrivePath::set_heights: " + std::to_string(heights_m.size()) + " heights for " +
                                    std::to_string(m) + " samples");
    for (double z : heights_m)
        if (!std::isfinite(z)) throw std::invalid_argument("DrivePath::set_heights: a height is not finite");
    heights_ = heights_m;
    // Central differences over half the window each side: a triangulated ground's slope steps
    // at every triangle edge, and a body spanning a wheelbase follows the mean of it.
    const double step = closed_ ? length_m_ / static_cast<double>(m) : length_m_ / static_cast<double>(m - 1);
    const long half = std::max(1L, std::lround(0.5 * vertical_window_m / step));
    auto z = [&](long k) {
        const long n = static_cast<long>(m);
        if (closed_) return heights_[static_cast<std::size_t>(((k % n) + n) % n)];
        return heights_[static_cast<std::size_t>(std::clamp(k, 0L, n - 1))];
    };
    grades_.assign(m, 0.0);
    vertical_curvatures_.assign(m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
        const long k = static_cast<long>(i);
        // An open path's ends use the window they have.
        const long lo = closed_ ? k - half : std::max(0L, k - half);
        const long hi = closed_ ? k + half : std::min(static_cast<long>(m) - 1, k + half);
        const double back = static_cast<double>(k - lo) * step, ahead = static_cast<double>(hi - k) * step;
        if (back + ahead <= 0.0) continue;
        grades_[i] = (z(hi) - z(lo)) / (back + ahead);
        if (back > 0.0 && ahead > 0.0)
            vertical_curvatures_[i] = 2.0 * ((z(hi) - z(k)) / ahead - (z(k) - z(lo)) / back) / (back + ahead);
    }
}

double DrivePath::grade_at(double station_m) const {
    if (heights_.empty()) return 0.0;
    const Place q = place(*this, station_m);
    return grades_[q.i] + q.f * (grades_[q.j] - grades_[q.i]);
}

double DrivePath::vertical_curvature_at(double station_m) const {
    if (heights_.empty()) return 0.0;
    const Place q = place(*this, station_m);
    return vertical_curvatures_[q.i] + q.f * (vertical_curvatures_[q.j] - vertical_curvatures_[q.i]);
}

PathLocation DrivePath::foot_on_segment(PlanePoint p, std::size_t i) const {
    const Foot ft = foot_of(samples_, p, i);
    const double len = std::sqrt(ft.len2);
    PathLocation loc;
    loc.sample = i;
    loc.station_m = wrap(stations_[i] + ft.f * len);
    loc.heading_rad = headings_[i] + ft.f * heading_steps_[i];
    const double fx = ft.a.x_m + ft.f * ft.ex, fy = ft.a.y_m + ft.f * ft.ey;
    const double d = std::hypot(p.x_m - fx, p.y_m - fy);
    // Left of the direction of travel is positive.
    const double side = len > 0.0 ? ft.ex * (p.y_m - ft.a.y_m) - ft.ey * (p.x_m - ft.a.x_m) : 0.0;
    loc.offset_m = side >= 0.0 ? d : -d;
    return loc;
}

PathLocation DrivePath::locate(PlanePoint p) const {
    const std::size_t m = samples_.size();
    const std::size_t segs = closed_ ? m : m - 1;
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < segs; ++i) {
        const double d2 = distance2(samples_, p, i);
        if (d2 < best_d2) {
            best_d2 = d2;
            best = i;
        }
    }
    return foot_on_segment(p, best);
}

PathLocation DrivePath::locate(PlanePoint p, std::size_t hint, double window_m) const {
    const std::size_t m = samples_.size();
    const std::size_t segs = closed_ ? m : m - 1;
    const long w = std::max(2L, static_cast<long>(std::ceil(window_m / spacing_m_)));
    if (2 * w + 1 >= static_cast<long>(segs)) return locate(p);
    const long centre = static_cast<long>(std::min(hint, segs - 1));
    const long count = static_cast<long>(segs);
    // |k| <= w < segs / 2, so one wrap is enough (and cheaper than two integer divisions).
    auto segment = [&](long k) -> long {
        long i = centre + k;
        if (closed_) i = i < 0 ? i + count : (i >= count ? i - count : i);
        else if (i < 0 || i >= count) return -1;
        return i;
    };
    // The first nearest segment in window order, as a plain scan finds it. The hint's segment is
    // measured first, so that its distance bounds the rest: no point of segment i is nearer than
    // |p − sample i| less the longest segment, and most of the window is ruled out by that alone.
    long best_k = 0;
    double best_d2 = distance2(samples_, p, static_cast<std::size_t>(centre));
    const double slack = longest_segment_m_ * (1.0 + 1e-9) + 1e-9;
    auto reach2 = [&] {
        const double r = std::sqrt(best_d2) + slack;
        return r * r;
    };
    double bound2 = reach2();
    for (long k = -w; k <= w; ++k) {
        const long i = segment(k);
        if (i < 0 || k == 0) continue;
        const PlanePoint& a = samples_[static_cast<std::size_t>(i)];
        const double sx = p.x_m - a.x_m, sy = p.y_m - a.y_m;
        if (sx * sx + sy * sy > bound2) continue;
        const double d2 = distance2(samples_, p, static_cast<std::size_t>(i));
        if (d2 < best_d2 || (d2 == best_d2 && k < best_k)) {
            best_d2 = d2;
            best_k = k;
            bound2 = reach2();
        }
    }
    return foot_on_segment(p, static_cast<std::size_t>(segment(best_k)));
}

DrivePath DrivePath::offset(double offset_m) const {
    std::vector<PlanePoint> pts;
    pts.reserve(samples_.size());
    for (std::size_t i = 0; i < samples_.size(); ++i)
        pts.push_back({samples_[i].x_m - offset_m * std::sin(headings_[i]), samples_[i].y_m + offset_m * std::cos(headings_[i])});
    return DrivePath(pts, width_m_, closed_, spacing_m_);
}

} // namespace vde
