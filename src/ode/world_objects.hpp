// The world's objects (WorldSettings::objects) as ODE geoms: static obstacles in a uniform
// grid, which a car's box queries cheaply however many trees stand elsewhere, and dynamic
// props as bodies that fall asleep once settled (then they cost nothing until something hits
// them). Every contact goes through the ContactLog, with the two materials combined.
#pragma once

#include <memory>
#include <vector>

#include <ode/ode.h>

#include "ode/contact_log.hpp"
#include "ode/geom_grid.hpp"
#include "ode/terrain.hpp"
#include "vde/world_settings.hpp"

namespace vde::ode {

class WorldObjects {
public:
    WorldObjects(const WorldSettings& world, dWorldID ode_world, const Terrain& terrain);
    ~WorldObjects();
    WorldObjects(const WorldObjects&) = delete;
    WorldObjects& operator=(const WorldObjects&) = delete;

    // Before this step's collisions: the awake props' places in the grid.
    void refresh() const;
    // This step's contacts between a car (its space, whose geoms carry PartyTags) and every
    // object near it. Wheels do not touch ramps here: their tyres drive on them.
    void collide_car(dSpaceID car, ContactLog& log, dJointGroupID contacts) const;
    // This step's contacts of the awake props with the terrain, the static objects and the other props.
    void collide_props(const Terrain& terrain, ContactLog& log, dJointGroupID contacts) const;

    int count() const { return static_cast<int>(objects_.size()); }
    ObjectState state(int id) const;

    // The ramps' triangle meshes, which the tyres take as ground, with the surface each gives.
    struct Drivable {
        dGeomID geom;
        int surface; // index into WorldSettings::surfaces, -1 the base surface
    };
    const std::vector<Drivable>& drivable() const { return drivable_; }
    // What a car's body and wheels are made of, against the objects.
    ContactMaterial bodywork() const { return bodywork_; }

private:
    struct Built;
    void build(const WorldSettings& world, const Terrain& terrain);
    void collide_pair(dGeomID a, dGeomID b, ContactLog& log, dJointGroupID contacts) const;
    ContactMaterial material_of(const PartyTag* tag) const;
    void wake(Built& b) const;
    void sleep(Built& b) const;

    dWorldID world_;
    std::vector<WorldObject> objects_;
    std::vector<Material> materials_;
    ContactMaterial bodywork_;
    std::vector<std::unique_ptr<Built>> built_; // one per object
    std::vector<Drivable> drivable_;
    std::vector<int> props_;                    // object ids of the dynamic ones
    std::vector<int> prop_cells_;               // each prop's number in props_grid_
    GeomGrid statics_{8.0}; // m cells: about a car's length
    mutable GeomGrid props_grid_{8.0}; // moved for the awake props at the start of each step
    dSpaceID prop_space_ = nullptr;
};

} // namespace vde::ode
