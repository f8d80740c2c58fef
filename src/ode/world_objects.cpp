#include "ode/world_objects.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/collision_mesh.hpp"
#include "core/object_shapes.hpp"
#include "vde/errors.hpp"
#include "ode/vec_math.hpp"

namespace vde::ode {

namespace {

constexpr int max_contacts_per_pair = 8;


void yaw_rotation(double yaw, dMatrix3 R) { dRFromAxisAndAngle(R, 0, 0, 1, yaw); }

} // namespace

// What one object is in ODE, and the arrays its geoms point into (ODE does not copy them).
struct WorldObjects::Built {
    PartyTag tag;
    std::vector<dGeomID> geoms;
    dBodyID body = nullptr;         // a prop's while it is awake; asleep it has none
    bool prop = false;
    dMass mass{};                   // a prop's, to make its body again when it wakes
    Vec3 com_m;                     // centre of mass in the object frame (props), m
    Vec3 origin_m;                  // object-frame origin, world (static), m
    std::vector<dReal> planes, points;
    std::vector<unsigned> polygons;
    std::vector<double> vertices;
    std::vector<dTriIndex> indices;
    dTriMeshDataID mesh = nullptr;
    ~Built() {
        for (dGeomID g : geoms) dGeomDestroy(g);
        if (mesh) dGeomTriMeshDataDestroy(mesh);
        if (body) dBodyDestroy(body);
    }
};

namespace {

// Faces turned so each runs counter-clockwise seen from outside (what ODE's convex and trimesh
// colliders expect), whatever order the hull listed them in.
std::vector<std::vector<int>> outward_faces(const core::ConvexHull& h, Vec3* centroid_out = nullptr) {
    Vec3 centroid;
    for (const Vec3& p : h.points) centroid = centroid + p;
    centroid = (1.0 / static_cast<double>(h.points.size())) * centroid;
    std::vector<std::vector<int>> faces = h.faces;
    for (auto& f : faces) {
        const Vec3 a = h.points[f[0]], b = h.points[f[1]], c = h.points[f[2]];
        if (dot(cross(b - a, c - a), a - centroid) < 0.0) std::reverse(f.begin(), f.end());
    }
    if (centroid_out) *centroid_out = centroid;
    return faces;
}

} // namespace

WorldObjects::WorldObjects(const WorldSettings& world, dWorldID ode_world, const Terrain& terrain)
    : world_(ode_world), objects_(world.objects), materials_(world.materials), bodywork_{world.body_friction, 0.0} {
    prop_space_ = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(prop_space_, 0);

    try {
        build(world, terrain);
    } catch (...) { // the destructor will not run: free what exists
        built_.clear();
        dSpaceDestroy(prop_space_);
        throw;
    }
}

void WorldObjects::build(const WorldSettings& world, const Terrain& terrain) {
    for (std::size_t id = 0; id < objects_.size(); ++id) {
        const WorldObject& o = objects_[id];
        auto b = std::make_unique<Built>();
        b->tag = {ContactOther::object, static_cast<int>(id), -1};
        const bool prop = o.mass_kg > 0.0;
        dSpaceID space = prop ? prop_space_ : nullptr; // statics go in the grid instead
        const Vec3 base{o.x_m, o.y_m, terrain.height(o.x_m, o.y_m) + o.z_m};
        b->origin_m = base;
        const core::MassProperties mp = core::solid_mass_properties(o, o.mass_kg);
        // A prop's geoms sit in its centre-of-mass frame; a static object's in its own frame.
        const Vec3 shift = prop ? -1.0 * mp.centre_m : Vec3{};
        b->com_m = mp.centre_m;
        // ODE wants a convex geom's origin inside the hull (every plane's offset positive): a
        // static hull sits about its vertices' mean, which `inside` returns for placing it; a
        // prop's about its centre of mass.
        auto convex = [&](const core::ConvexHull& h, Vec3* inside) {
            Vec3 mean;
            for (const Vec3& p : h.points) mean = mean + p;
            mean = (1.0 / static_cast<double>(h.points.size())) * mean;
            const Vec3 off = prop ? shift : -1.0 * mean;
            if (inside) *inside = mean;
            const auto faces = outward_faces(h);
            for (const Vec3& p : h.points) b->points.insert(b->points.end(), {p.x + off.x, p.y + off.y, p.z + off.z});
            for (const auto& f : faces) {
                const Vec3 a = h.points[f[0]] + off, c1 = h.points[f[1]] + off, c2 = h.points[f[2]] + off;
                const Vec3 n = normalised(cross(c1 - a, c2 - a));
                b->planes.insert(b->planes.end(), {n.x, n.y, n.z, dot(n, a)});
                b->polygons.push_back(static_cast<unsigned>(f.size()));
                for (int k : f) b->polygons.push_back(static_cast<unsigned>(k));
            }
            return dCreateConvex(space, b->planes.data(), static_cast<unsigned>(faces.size()), b->points.data(),
                                 static_cast<unsigned>(h.points.size()), b->polygons.data());
        };
        auto at = [&](dGeomID g, const Vec3& local) { // a static geom at a point of the object frame
            dMatrix3 R;
            yaw_rotation(o.yaw_rad, R);
            const Vec3 p = base + rotate(R, local);
            dGeomSetPosition(g, p.x, p.y, p.z);
            dGeomSetRotation(g, R);
            b->geoms.push_back(g);
        };
        // Boxes, cylinders and spheres have their centre of mass at their centre: a prop's geom
        // sits on its body with no offset; a static one is placed.
        auto centred = [&](dGeomID g, const Vec3& centre_in_object) {
            if (prop) b->geoms.push_back(g);
            else at(g, centre_in_object);
        };
        switch (o.shape) {
        case ObjectShape::box: centred(dCreateBox(space, o.size_x_m, o.size_y_m, o.size_z_m), {0, 0, 0.5 * o.size_z_m}); break;
        case ObjectShape::cylinder: centred(dCreateCylinder(space, o.radius_m, o.height_m), {0, 0, 0.5 * o.height_m}); break;
        case ObjectShape::sphere: centred(dCreateSphere(space, o.radius_m), {0, 0, o.radius_m}); break;
        case ObjectShape::cone: {
            Vec3 c;
            dGeomID g = convex(core::cone_hull(o), &c);
            if (prop) b->geoms.push_back(g);
            else at(g, c);
            break;
        }
        case ObjectShape::tree:
            at(dCreateCylinder(space, o.radius_m, o.height_m), {0, 0, 0.5 * o.height_m});
            at(dCreateSphere(space, o.crown_radius_m), {0, 0, o.height_m});
            break;
        case ObjectShape::rock: {
            Vec3 c;
            dGeomID g = convex(core::rock_hull(o), &c);
            at(g, c);
            break;
        }
        case ObjectShape::ramp: {
            const core::ConvexHull h = core::ramp_hull(o);
            for (const Vec3& p : h.points) b->vertices.insert(b->vertices.end(), {p.x, p.y, p.z});
            for (const auto& f : outward_faces(h))
                for (std::size_t k = 1; k + 1 < f.size(); ++k)
                    b->indices.insert(b->indices.end(), {static_cast<dTriIndex>(f[0]), static_cast<dTriIndex>(f[k]),
                                                         static_cast<dTriIndex>(f[k + 1])});
            b->mesh = dGeomTriMeshDataCreate();
            dGeomTriMeshDataBuildDouble(b->mesh, b->vertices.data(), 3 * sizeof(double),
                                        static_cast<int>(b->vertices.size() / 3), b->indices.data(),
                                        static_cast<int>(b->indices.size()), 3 * sizeof(dTriIndex));
            dGeomID g = dCreateTriMesh(space, b->mesh, nullptr, nullptr, nullptr);
            at(g, {});
            drivable_.push_back({g, o.surface});
            break;
        }
        case ObjectShape::mesh: {
            // Checked when the world was loaded; a world built in code with a bad mesh throws here.
            core::TriangleMesh m;
            try {
                m = core::load_collision_mesh(o.mesh, o.mesh_scale);
            } catch (const std::runtime_error& e) {
                throw FileError(world.source_path.empty() ? "<code>" : world.source_path, 0,
                                "objects[" + std::to_string(id + 1) + "].mesh",
                                "cannot read the mesh '" + o.mesh + "': " + e.what());
            }
            b->vertices = std::move(m.vertices);
            b->indices.assign(m.indices.begin(), m.indices.end());
            b->mesh = dGeomTriMeshDataCreate();
            dGeomTriMeshDataBuildDouble(b->mesh, b->vertices.data(), 3 * sizeof(double),
                                        static_cast<int>(b->vertices.size() / 3), b->indices.data(),
                                        static_cast<int>(b->indices.size()), 3 * sizeof(dTriIndex));
            at(dCreateTriMesh(space, b->mesh, nullptr, nullptr, nullptr), {});
            break;
        }
        }
        if (prop) {
            b->prop = true;
            dMassSetParameters(&b->mass, o.mass_kg, 0, 0, 0, mp.inertia_kgm2.x, mp.inertia_kgm2.y, mp.inertia_kgm2.z, 0, 0, 0);
            // A prop stands square on the ground under it, so it does not rock into place on a slope.
            dMatrix3 yaw, tilt, R;
            yaw_rotation(o.yaw_rad, yaw);
            const Vec3 n = terrain.normal(o.x_m, o.y_m);
            const Vec3 axis = cross(Vec3{0, 0, 1}, n);
            if (length(axis) > 1e-9) dRFromAxisAndAngle(tilt, axis.x, axis.y, axis.z, std::acos(std::clamp(n.z, -1.0, 1.0)));
            else dRSetIdentity(tilt);
            dMultiply0_333(R, tilt, yaw);
            const Vec3 c = base + rotate(R, mp.centre_m);
            for (dGeomID g : b->geoms) {
                dGeomSetPosition(g, c.x, c.y, c.z);
                dGeomSetRotation(g, R);
            }
            wake(*b);
            props_.push_back(static_cast<int>(id));
        }
        for (dGeomID g : b->geoms) {
            dGeomSetData(g, &b->tag);
            if (!prop) statics_.insert(g);
        }
        if (prop) prop_cells_.push_back(props_grid_.insert(b->geoms.front()));
        built_.push_back(std::move(b));
    }
}

WorldObjects::~WorldObjects() {
    built_.clear();
    dSpaceDestroy(prop_space_);
}

// A prop wakes as a fresh body where its geom rests, at rest: sleeping, it had none.
void WorldObjects::wake(Built& b) const {
    b.body = dBodyCreate(world_);
    dBodySetMass(b.body, &b.mass);
    dGeomID g = b.geoms.front();
    const dReal* p = dGeomGetPosition(g);
    dBodySetPosition(b.body, p[0], p[1], p[2]);
    dBodySetRotation(b.body, dGeomGetRotation(g));
    dGeomSetBody(g, b.body);
    // Attaching the body marks the geom's box stale, and a prop wakes in the middle of a car's
    // collision pass, whose next pair with this geom asserts a fresh box: recompute it (the
    // body is where the geom was, so the box is the same).
    dReal box[6];
    dGeomGetAABB(g, box);
    // ODE's auto-disable only tells when it has settled (half a second nearly still); refresh()
    // then takes the body away, so a sleeping prop costs the world step nothing at all.
    dBodySetAutoDisableFlag(b.body, 1);
    dBodySetAutoDisableLinearThreshold(b.body, 0.05); // m/s
    dBodySetAutoDisableAngularThreshold(b.body, 0.1); // rad/s
    dBodySetAutoDisableSteps(b.body, 0);
    dBodySetAutoDisableTime(b.body, 0.5); // s
    // Judged on the mean of the last 20 steps' speeds: a cone resting on two triangles of a slope
    // jitters above the thresholds from one step to the next while going nowhere.
    dBodySetAutoDisableAverageSamplesCount(b.body, 20);
}

void WorldObjects::sleep(Built& b) const {
    dGeomSetBody(b.geoms.front(), nullptr); // the geom keeps the body's last pose
    dBodyDestroy(b.body);
    b.body = nullptr;
}

ContactMaterial WorldObjects::material_of(const PartyTag* tag) const {
    if (!tag) return ground_material;
    if (tag->kind == ContactOther::vehicle) return tag->part < 0 ? bodywork_ : tyre_rubber;
    const Material& m = materials_[static_cast<std::size_t>(objects_[static_cast<std::size_t>(tag->id)].material)];
    return {m.friction, m.restitution};
}

void WorldObjects::collide_pair(dGeomID a, dGeomID b, ContactLog& log, dJointGroupID contacts) const {
    const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (!ba && !bb) return;
    if (ba == bb) return;
    const auto* ta = static_cast<const PartyTag*>(dGeomGetData(a));
    const auto* tb = static_cast<const PartyTag*>(dGeomGetData(b));
    auto is_ramp = [&](const PartyTag* t) {
        return t && t->kind == ContactOther::object && objects_[static_cast<std::size_t>(t->id)].shape == ObjectShape::ramp;
    };
    auto is_wheel = [](const PartyTag* t) { return t && t->kind == ContactOther::vehicle && t->part >= 0; };
    auto is_static = [&](const PartyTag* t) {
        return t && t->kind == ContactOther::object && objects_[static_cast<std::size_t>(t->id)].mass_kg == 0.0;
    };
    if ((is_wheel(ta) && is_ramp(tb)) || (is_wheel(tb) && is_ramp(ta))) return; // the tyre's own contact
    std::array<dContactGeom, max_contacts_per_pair> raw{};
    const int n = dCollide(a, b, max_contacts_per_pair, raw.data(), sizeof(dContactGeom));
    if (n == 0) return;
    for (const PartyTag* t : {ta, tb}) // a sleeping prop that is touched wakes
        if (t && t->kind == ContactOther::object) {
            Built& o = *built_[static_cast<std::size_t>(t->id)];
            if (o.prop && !o.body) wake(o);
        }
    const ContactMaterial ma = material_of(ta), mb = material_of(tb);
    for (int i = 0; i < n; ++i) {
        // A car body's crush zone takes what fixed objects it hits softly, until it has given its
        // full depth. A prop is too light to crush a car: its contact stays rigid.
        const double mu = ma.friction * mb.friction; // the rule of log.add
        if (ta && ta->crush && is_static(tb) && ta->crush->take(raw[i], true, tb, mu)) continue;
        if (tb && tb->crush && is_static(ta) && tb->crush->take(raw[i], false, ta, mu)) continue;
        log.add(world_, contacts, raw[i], ta, tb, ma, mb);
    }
}

namespace {
struct PairContext {
    const WorldObjects* self;
    ContactLog* log;
    dJointGroupID contacts;
    void (*pair)(const PairContext&, dGeomID, dGeomID);
};

void near_callback(void* data, dGeomID a, dGeomID b) {
    const auto* c = static_cast<const PairContext*>(data);
    if (dGeomIsSpace(a) || dGeomIsSpace(b)) {
        dSpaceCollide2(a, b, data, &near_callback);
        return;
    }
    c->pair(*c, a, b);
}

} // namespace

void WorldObjects::collide_car(dSpaceID car, ContactLog& log, dJointGroupID contacts) const {
    PairContext ctx{this, &log, contacts, [](const PairContext& c, dGeomID a, dGeomID b) {
                        c.self->collide_pair(a, b, *c.log, c.contacts);
                    }};
    dReal box[6];
    dGeomGetAABB(reinterpret_cast<dGeomID>(car), box);
    statics_.query(box, [&](dGeomID g) {
        dSpaceCollide2(reinterpret_cast<dGeomID>(car), g, &ctx, &near_callback);
    });
    props_grid_.query(box, [&](dGeomID g) {
        dSpaceCollide2(reinterpret_cast<dGeomID>(car), g, &ctx, &near_callback);
    });
}

void WorldObjects::refresh() const {
    for (std::size_t i = 0; i < props_.size(); ++i)
    {
        Built& b = *built_[static_cast<std::size_t>(props_[i])];
        if (!b.body) continue;
        if (!dBodyIsEnabled(b.body)) sleep(b);
        else props_grid_.update(prop_cells_[i]);
    }
}

void WorldObjects::collide_props(const Terrain& terrain, ContactLog& log, dJointGroupID contacts) const {
    if (props_.empty()) return;
    for (std::size_t i = 0; i < props_.size(); ++i) {
        const Built& p = *built_[static_cast<std::size_t>(props_[i])];
        if (!p.body) continue; // asleep: it rests on what it rested on
        dGeomID g = p.geoms.front();
        collide_pair(g, terrain.geom(), log, contacts);
        dReal box[6];
        dGeomGetAABB(g, box);
        statics_.query(box, [&](dGeomID s) { collide_pair(g, s, log, contacts); });
        const int me = props_[i];
        props_grid_.query(box, [&](dGeomID q) {
            const auto* t = static_cast<const PartyTag*>(dGeomGetData(q));
            if (t->id == me) return;
            // A pair of awake props is made once, when the one with the lower id goes first.
            if (t->id < me && dGeomGetBody(q)) return;
            collide_pair(g, q, log, contacts);
        });
    }
}

ObjectState WorldObjects::state(int id) const {
    const Built& b = *built_.at(static_cast<std::size_t>(id));
    const WorldObject& o = objects_[static_cast<std::size_t>(id)];
    ObjectState s;
    if (!b.prop) {
        s.position_m = b.origin_m;
        s.orientation = {std::cos(0.5 * o.yaw_rad), 0.0, 0.0, std::sin(0.5 * o.yaw_rad)};
        return s;
    }
    dGeomID g = b.geoms.front(); // a prop's geom is where its body is, awake or asleep
    s.position_m = to_vec(dGeomGetPosition(g)) - rotate(dGeomGetRotation(g), b.com_m);
    dQuaternion q;
    dGeomGetQuaternion(g, q);
    s.orientation = {q[0], q[1], q[2], q[3]};
    if (b.body) s.velocity_m_s = to_vec(dBodyGetLinearVel(b.body));
    s.dynamic = true;
    s.asleep = !b.body;
    return s;
}

} // namespace vde::ode
