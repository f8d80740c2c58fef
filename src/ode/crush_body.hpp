// A car body's crush zones in the ODE world (issue 13): the body's contacts with objects that
// fall in a zone are not rigid contacts but the zone's crush force, applied at the contact
// before the step; the body box's penetration into what it hit is the zone's dynamic crush. Past
// a zone's max crush the structure is rigid: a rigid contact takes the rest.
#pragma once

#include <vector>

#include <ode/ode.h>

#include "core/crush_zone.hpp"
#include "ode/contact_log.hpp"
#include "vde/vehicle_settings.hpp"

namespace vde::ode {

// Where a zone's face lies across the body, in the chassis body's frame: the face spans
// centre_m ± width/2 along `across` (a front zone's runs along the body's y axis). A zero
// `across` (the roof) meets what it hits over its whole width.
struct ZoneFace {
    Vec3 across;
    double centre_m = 0.0; // the face's middle along `across`, from the chassis body's origin, m
};

class CrushBody final : public CrushSink {
public:
    // faces: one per zone, same order. mass_kg: the whole car's, step_s: the simulation's (see
    // the stiffness cap in the .cpp).
    CrushBody(const std::vector<CrushZoneSettings>& zones, const std::vector<ZoneFace>& faces, dBodyID chassis,
              const PartyTag* tag, double mass_kg, double step_s);

    bool take(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) override;
    bool take_car(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) override;
    // After the collision phase: each zone's force on the body (and the reaction on a movable
    // other) for the step, and its record in the log.
    void apply(ContactLog& log, double step_s);

    // The body on the terrain (a roof in a rollover, a nose after a jump) stays a rigid contact,
    // so that a car can come to rest on its roof; the work that contact does against the
    // approach crushes the zone instead (core::CrushZone::absorb). terrain_zone gives a
    // body-terrain contact's zone (the body is geom.g1) and lowers its depth by the zone's
    // permanent crush, because the face has moved in; -1: no zone, the contact is unchanged.
    int terrain_zone(dContactGeom& geom) const;
    // The rigid terrain contact of `zone` made for geom; fb: the feedback the contact log set on
    // it, or null when nothing logs contacts (this body then sets its own).
    void note_terrain(int zone, const dContactGeom& geom, dJointID joint, const dJointFeedback* fb);
    // After the step: each zone's terrain contacts' work crushes it.
    void finish_terrain(double step_s);

    bool empty() const { return zones_.empty(); }
    const std::vector<core::CrushZone>& zones() const { return zones_; }
    void repair();
    // Carries a crash over to a rebuilt body (teleport, reset keep the damage).
    void continue_from(const CrushBody& old) { zones_ = old.zones_; }

private:
    // The zone a contact belongs to from the side it pushes: the normal into the car, in the
    // car's frame, within 45° of the zone's inward direction. -1: none.
    int zone_of(const Vec3& normal_into_car) const;
    // How much of zone k's face meets `other` (CRASH3's damaged width), m: the overlap across the
    // face of the face and the other's extent, within (0, width]. The other's extent is its
    // box's, or its bounding box's for any other shape; another car's is its own zone's face
    // where that lies along the same line.
    double engaged_width(std::size_t k, dGeomID other, const CrushBody* other_body, int other_zone) const;
    // Zone k's face across the world: its line (unit), and the span along it, m. False: no face
    // line (the roof).
    bool face_span(std::size_t k, Vec3& across, double& lo, double& hi) const;
    struct Hit {
        bool any = false;
        double depth = 0.0;        // deepest penetration this step, m
        Vec3 point, normal;        // of the deepest contact; normal into the car
        dBodyID other = nullptr;   // the other side's body, if it moves
        dGeomID other_geom = nullptr;
        PartyTag other_tag;
        bool other_is_terrain = true;
        double friction = 0.0;
    };
    // The zone's force at a point: `normal_n` along n (into this car) and the Coulomb friction
    // it carries against the sliding there; applied to this body and, reversed, to `other`.
    // Returns the whole force on this body, N, and sets the approach speed along n there, m/s.
    Vec3 push(double normal_n, const Vec3& point, const Vec3& n, double friction, dBodyID other,
              double& approach_m_s);
    // A contact with another car's body this step, kept by one of the two cars (the lower index
    // of those with zones): the deepest per pair of zones.
    struct CarHit {
        int zone = -1, other_zone = -1; // -1: that side is rigid there
        CrushBody* other_body = nullptr; // the other car's zones, or null
        dBodyID other = nullptr;
        dGeomID other_geom = nullptr;
        PartyTag other_tag;
        double depth = 0.0;
        Vec3 point, normal; // normal into this car
        double friction = 0.0;
    };
    void apply_car_hit(CarHit& h, ContactLog& log, double step_s);
    std::vector<core::CrushZone> zones_;
    std::vector<ZoneFace> faces_;
    std::vector<Hit> hits_;
    std::vector<CarHit> car_hits_;
    struct TerrainTouch {
        int zone = -1;
        Vec3 point, normal;               // normal into the car
        double approach_m_s = 0.0;        // along the normal before the step
        const dJointFeedback* feedback = nullptr;
    };
    std::vector<TerrainTouch> terrain_;
    std::vector<dJointFeedback> own_feedback_; // for terrain contacts when no log keeps feedback
    std::vector<double> terrain_work_;         // per zone, this step, J
    dBodyID chassis_;
    const PartyTag* tag_;
};

} // namespace vde::ode
