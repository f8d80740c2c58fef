#include "ode/geom_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vde::ode {

std::int64_t GeomGrid::cell(double x) const { return static_cast<std::int64_t>(std::floor(x / cell_)); }

GeomGrid::Cells GeomGrid::cells_of(const Box& b) const {
    return {cell(b.v[0]), cell(b.v[1]), cell(b.v[2]), cell(b.v[3])};
}

void GeomGrid::add(int k, const Cells& c) {
    if ((c.x1 - c.x0 + 1) * (c.y1 - c.y0 + 1) > max_cells_per_geom) {
        oversize_.push_back(k);
        return;
    }
    for (std::int64_t ix = c.x0; ix <= c.x1; ++ix)
        for (std::int64_t iy = c.y0; iy <= c.y1; ++iy) cells_[key(ix, iy)].push_back(k);
}

void GeomGrid::remove(int k, const Cells& c) {
    auto drop = [k](std::vector<int>& list) { list.erase(std::remove(list.begin(), list.end(), k), list.end()); };
    if ((c.x1 - c.x0 + 1) * (c.y1 - c.y0 + 1) > max_cells_per_geom) {
        drop(oversize_);
        return;
    }
    for (std::int64_t ix = c.x0; ix <= c.x1; ++ix)
        for (std::int64_t iy = c.y0; iy <= c.y1; ++iy) {
            auto it = cells_.find(key(ix, iy));
            if (it != cells_.end()) drop(it->second);
        }
}

int GeomGrid::insert(dGeomID g) {
    Box b;
    dGeomGetAABB(g, b.v);
    const int k = static_cast<int>(geoms_.size());
    geoms_.push_back(g);
    boxes_.push_back(b);
    seen_.push_back(0);
    ranges_.push_back(cells_of(b));
    add(k, ranges_.back());
    return k;
}

void GeomGrid::update(int k) {
    Box& b = boxes_[static_cast<std::size_t>(k)];
    dGeomGetAABB(geoms_[static_cast<std::size_t>(k)], b.v);
    const Cells now = cells_of(b);
    Cells& was = ranges_[static_cast<std::size_t>(k)];
    if (now == was) return;
    remove(k, was);
    add(k, now);
    was = now;
}

} // namespace vde::ode
