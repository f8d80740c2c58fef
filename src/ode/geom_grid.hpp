// A uniform grid over geoms, by their boxes: a query with a car's box visits only the cells it
// covers, so a car's collision cost does not grow with the trees and sleeping props elsewhere. ODE's
// quadtree space keeps every geom that straddles a cell line in the coarser cell above, so a
// wood laid on a 4 m grid left ~150 trunks and crowns on the root's own list, tested by every
// query (35 % on a car's step); its hash space's query against one geom tests all of them.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <ode/ode.h>

namespace vde::ode {

class GeomGrid {
public:
    explicit GeomGrid(double cell_m) : cell_(cell_m) {}
    // Registers a geom in every cell its box touches; returns its number for update().
    int insert(dGeomID g);
    // Re-reads a moved geom's box and moves it to the cells it touches now.
    void update(int k);
    // Calls f(geom) once for each geom whose box overlaps `box` (ODE's AABB order: x lo, x hi,
    // y lo, y hi, z lo, z hi), in the order they were inserted within each cell.
    template <class F>
    void query(const dReal* box, F&& f) const {
        if (geoms_.empty()) return;
        ++stamp_;
        for (int k : oversize_) visit(k, box, f);
        const std::int64_t x0 = cell(box[0]), x1 = cell(box[1]), y0 = cell(box[2]), y1 = cell(box[3]);
        for (std::int64_t ix = x0; ix <= x1; ++ix)
            for (std::int64_t iy = y0; iy <= y1; ++iy) {
                const auto it = cells_.find(key(ix, iy));
                if (it == cells_.end()) continue;
                for (int k : it->second) visit(k, box, f);
            }
    }
    bool empty() const { return geoms_.empty(); }

private:
    template <class F>
    void visit(int k, const dReal* box, F& f) const {
        if (seen_[static_cast<std::size_t>(k)] == stamp_) return;
        seen_[static_cast<std::size_t>(k)] = stamp_;
        const dReal* q = boxes_[static_cast<std::size_t>(k)].v;
        if (box[0] <= q[1] && q[0] <= box[1] && box[2] <= q[3] && q[2] <= box[3] && box[4] <= q[5] && q[4] <= box[5])
            f(geoms_[static_cast<std::size_t>(k)]);
    }
    // A geom covering more cells than this (a long wall, a big mesh) is tested by every query
    // instead: a few such are cheaper than registering one in thousands of cells.
    static constexpr std::int64_t max_cells_per_geom = 1024;
    struct Box {
        dReal v[6];
    };
    struct Cells {
        std::int64_t x0, x1, y0, y1;
        bool operator==(const Cells&) const = default;
    };
    Cells cells_of(const Box& b) const;
    void add(int k, const Cells& c);
    void remove(int k, const Cells& c);
    std::int64_t cell(double x) const;
    static std::int64_t key(std::int64_t ix, std::int64_t iy) { return ix * 4294967311LL + iy; }
    double cell_;
    std::vector<dGeomID> geoms_;
    std::vector<Box> boxes_;
    std::vector<Cells> ranges_; // the cells each geom is listed in (oversize ones: none)
    std::unordered_map<std::int64_t, std::vector<int>> cells_;
    std::vector<int> oversize_;
    mutable std::vector<std::uint32_t> seen_; // the query stamp each geom was last visited in
    mutable std::uint32_t stamp_ = 0;
};

} // namespace vde::ode
