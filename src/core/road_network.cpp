#include "core/road_network.hpp"

#include <algorithm>
#include <cmath>

namespace vde::core {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
// The bucket size, m, and the most buckets along a side (a 100 km world gets 100 m buckets).
constexpr double min_cell_m = 16.0;
constexpr int max_cells_per_side = 1024;

double reach_of(const Road& r, double extra) { return 0.5 * r.width_m + r.shoulder_m + extra; }
} // namespace

RoadNetwork::RoadNetwork(const std::vector<Road>& roads, double extra_reach_m)
    : extra_reach_m_(std::max(0.0, extra_reach_m)) {
    if (roads.empty()) return;
    roads_.reserve(roads.size());
    for (const Road& r : roads) roads_.emplace_back(r, sample_spacing_m);

    double xmin = infinity, ymin = infinity, xmax = -infinity, ymax = -infinity;
    for (const RoadSpline& r : roads_) {
        const double g = reach_of(r.road(), extra_reach_m_);
        for (const CentreLineSample& s : r.samples()) {
            xmin = std::min(xmin, s.x_m - g);
            xmax = std::max(xmax, s.x_m + g);
            ymin = std::min(ymin, s.y_m - g);
            ymax = std::max(ymax, s.y_m + g);
        }
    }
    cell_m_ = std::max({min_cell_m, (xmax - xmin) / max_cells_per_side, (ymax - ymin) / max_cells_per_side});
    x0_ = xmin;
    y0_ = ymin;
    nx_ = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell_m_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell_m_)));
    buckets_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
    for (int k = 0; k < size(); ++k) {
        const RoadSpline& r = roads_[static_cast<std::size_t>(k)];
        const double g = reach_of(r.road(), extra_reach_m_);
        const auto& s = r.samples();
        for (int seg = 0; seg < r.segment_count(); ++seg) {
            const CentreLineSample& a = s[static_cast<std::size_t>(seg)];
            const CentreLineSample& b = s[(static_cast<std::size_t>(seg) + 1) % s.size()];
            const int i0 = std::clamp(static_cast<int>(std::floor((std::min(a.x_m, b.x_m) - g - x0_) / cell_m_)), 0, nx_ - 1);
            const int i1 = std::clamp(static_cast<int>(std::floor((std::max(a.x_m, b.x_m) + g - x0_) / cell_m_)), 0, nx_ - 1);
            const int j0 = std::clamp(static_cast<int>(std::floor((std::min(a.y_m, b.y_m) - g - y0_) / cell_m_)), 0, ny_ - 1);
            const int j1 = std::clamp(static_cast<int>(std::floor((std::max(a.y_m, b.y_m) + g - y0_) / cell_m_)), 0, ny_ - 1);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                    buckets_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)]
                        .push_back({k, seg});
        }
    }
}

const std::vector<RoadNetwork::SegmentRef>* RoadNetwork::bucket(double x, double y) const {
    if (roads_.empty() || !(x >= x0_ && y >= y0_)) return nullptr; // also NaN
    const double fi = (x - x0_) / cell_m_, fj = (y - y0_) / cell_m_;
    if (!(fi < nx_ && fj < ny_)) return nullptr;
    const auto i = static_cast<std::size_t>(fi), j = static_cast<std::size_t>(fj);
    return &buckets_[j * static_cast<std::size_t>(nx_) + i];
}

CentreLinePoint RoadNetwork::near_road(int k, double x, double y) const {
    CentreLinePoint best;
    best.distance_m = infinity;
    const auto* b = bucket(x, y);
    if (!b) return best;
    const RoadSpline& r = roads_[static_cast<std::size_t>(k)];
    for (const SegmentRef& ref : *b) {
        if (ref.road != k) continue;
        const CentreLinePoint p = r.nearest_on_segment(ref.segment, x, y);
        if (p.distance_m < best.distance_m) best = p;
    }
    if (best.distance_m > reach_of(r.road(), extra_reach_m_)) best.distance_m = infinity;
    return best;
}

RoadNetwork::Hit RoadNetwork::covering(double x, double y, double extra_m) const {
    Hit hit;
    const auto* b = bucket(x, y);
    if (!b) return hit;
    // Segments are listed road by road, so the last road that covers the point is found by
    // keeping each road's nearest point and taking the highest index that is close enough.
    CentreLinePoint best;
    int current = -1;
    best.distance_m = infinity;
    auto settle = [&] {
        if (current >= 0 &&
            best.distance_m <= 0.5 * roads_[static_cast<std::size_t>(current)].road().width_m + extra_m) {
            hit.road = current;
            hit.point = best;
        }
    };
    for (const SegmentRef& ref : *b) {
        if (ref.road != current) {
            settle();
            current = ref.road;
            best.distance_m = infinity;
        }
        const CentreLinePoint p = roads_[static_cast<std::size_t>(ref.road)].nearest_on_segment(ref.segment, x, y);
        if (p.distance_m < best.distance_m) best = p;
    }
    settle();
    return hit;
}

double RoadNetwork::distance_to_road(double x, double y) const {
    double d = infinity;
    if (std::isnan(x) || std::isnan(y)) return d;
    for (const RoadSpline& r : roads_) d = std::min(d, r.nearest(x, y).distance_m - 0.5 * r.road().width_m);
    return d;
}

} // namespace vde::core
