// One crush zone's force law and its memory of the crash (CrushZoneSettings): the force on the
// body for a given dynamic crush, loading along A + B·C and unloading along the rebound line, and
// the deepest and residual crush so far. ODE-free: the ODE car feeds it the penetration of its
// body box into what it hit and applies the force.
#pragma once

#include "vde/vehicle_settings.hpp"

namespace vde::core {

class CrushZone {
public:
    explicit CrushZone(const CrushZoneSettings& s) : s_(s) {}

    // The zone's force, N, at a dynamic crush c (m, measured from the undamaged face): on the
    // loading line when c is deeper than ever, else on the unloading line from the deepest point.
    // Updates the deepest crush; c beyond max_crush_m is held there (the rigid contact takes over).
    // engaged_width_m: how much of the face met what it hit (CRASH3's damaged width: a pole
    // engages less than a wall), m; the law is per unit width, so the crush memory is the same
    // whatever the width.
    double force(double c) { return force(c, s_.width_m); }
    double force(double c, double engaged_width_m);
    // The same force without remembering the crush: for a search over where two zones in
    // series meet.
    double force_at(double c) const { return force_at(c, s_.width_m); }
    double force_at(double c, double engaged_width_m) const;
    // A rigid contact (the body on the terrain) took an impact that did `energy_j` of work
    // against the approach, J: the zone crushes along its loading line until the line's area
    // w·(A·c + B·c²/2) has grown by that energy, then unloads as force() would. A rigid contact
    // stops the approach in one step, so no pulse is modelled, only where the crush ends.
    void absorb(double energy_j);
    // The permanent crush the zone shows once unloaded, m.
    double residual_m() const { return residual_; }
    double deepest_m() const { return deepest_; }
    // Where the unloading line meets zero force: the undamaged face has moved in this far.
    void repair() { deepest_ = residual_ = 0.0; }
    const CrushZoneSettings& settings() const { return s_; }

    // The loading line's force per unit width of the face at crush c, N/m.
    double loading_per_width(double c) const { return s_.a_n_per_m + s_.b_n_per_m2 * c; }

private:
    CrushZoneSettings s_;
    double deepest_ = 0.0;
    double residual_ = 0.0;
};

} // namespace vde::core
