// The contacts of one step that involve a car's body or wheels and anything but the road under
// its tyres: each is made here, with a force feedback, so that after the step the collision
// events (vde::CollisionEvent) can say which parts touched, where, how hard and how fast.
#pragma once

#include <deque>
#include <vector>

#include <ode/ode.h>

#include "vde/simulation.hpp"

namespace vde::ode {

class CrushSink;

// What a geom belongs to, kept in its dGeomSetData. A geom without one is the terrain.
struct PartyTag {
    ContactOther kind = ContactOther::terrain;
    int id = -1;   // backend vehicle index, or object index
    int part = -1; // vehicle: -1 the body, k wheel k
    CrushSink* crush = nullptr; // a car body with crush zones: it takes its contacts with objects
};

// A car body whose crush zones turn contacts into the crush law's force (ode/crush_body.hpp).
class CrushSink {
public:
    virtual ~CrushSink() = default;
    // Offers a contact of the body (geom.g1 is the body when body_is_g1) with `other`, whose
    // materials combine to `friction` (the rigid contact's mu). True: the zone took it, make no
    // rigid contact. False: make one, with geom.depth reduced by the crush the zone has already
    // given way (the structure is rigid past its max crush).
    virtual bool take(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) = 0;
    // The same for a contact with another car's body (other->crush: its zones, if it has any):
    // the two cars' zones crush in series. True: taken; false: make a rigid contact with the
    // depth reduced by what the zones gave way.
    virtual bool take_car(dContactGeom& geom, bool body_is_g1, const PartyTag* other, double friction) = 0;
};

// Material of one side of a contact (vde/world_objects.hpp gives the rule for two).
struct ContactMaterial {
    double friction = 1.0;
    double restitution = 0.0;
};

// Tyre rubber and the ground are the reference materials: friction 1 leaves the other side's
// unchanged (a car body on the ground slides with its own body_friction). The tyres' grip on the
// road is the tyre model's business; these are for rigid contacts only.
inline constexpr ContactMaterial tyre_rubber{1.0, 0.0};
inline constexpr ContactMaterial ground_material{1.0, 0.0};

class ContactLog {
public:
    // Forgets last step's records (keeping which pairs touched, for CollisionEvent::began).
    void begin_step();
    // Makes a rigid contact between the bodies of g1 and g2 (either may be static) with the two
    // materials combined, and records it when one side is a car.
    void add(dWorldID world, dJointGroupID group, const dContactGeom& geom, const PartyTag* t1, const PartyTag* t2,
             const ContactMaterial& m1, const ContactMaterial& m2);
    // Records a contact joint made elsewhere (a car's body on the terrain, with its own
    // contact softness); geom.g1 carries t1 and geom.g2 t2. zone, crush_m: a crush zone that
    // takes the contact rigidly (a body on the terrain) and its crush so far. Returns the
    // feedback set on the joint, null when no car takes part.
    const dJointFeedback* record(dJointID joint, const dContactGeom& geom, const PartyTag* t1, const PartyTag* t2,
                                 int zone = -1, double crush_m = 0.0);
    // Records a force applied outside the solver (a crush zone's) as this step's contact between
    // `vehicle` (a car part's tag) and `other`: impulse on the car's part, N·s, world frame.
    void record_impulse(const PartyTag& vehicle, const PartyTag* other, const Vec3& point, const Vec3& normal_into_car,
                        const Vec3& impulse_n_s, double approach_m_s, int zone, double crush_m);
    // After the step: one event per pair of touching parts with at least min_impulse_n_s or that
    // began this step; vehicle ids are still backend indices.
    void collect(double step_s, double min_impulse_n_s, std::vector<CollisionEvent>& out);

private:
    struct Key {
        int vehicle, part;
        ContactOther other;
        int other_id, other_part;
        bool operator==(const Key&) const = default;
        bool operator<(const Key& k) const;
    };
    struct Record {
        Key key;
        dJointFeedback* feedback;
        bool vehicle_is_body1;
        Vec3 point, normal; // normal from the other into the vehicle
        double approach_m_s;
        Vec3 fixed_impulse;  // for a record with no feedback: the impulse itself, N·s
        int zone = -1;
        double crush_m = 0.0;
    };
    std::deque<dJointFeedback> feedback_; // grows only; addresses stay valid while ODE writes them
    std::size_t used_ = 0;
    std::vector<Record> records_;
    std::vector<Key> touching_, touched_before_; // sorted
};

} // namespace vde::ode
