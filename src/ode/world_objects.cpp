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
    dBodyID body = nullptr;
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
    // The quadtree covers the static objects' footprint; its leaves are some 16 m across.
    double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
    for (const WorldObject& o : objects_) {
        const double r = std::max(core::footprint_radius(o), 1.0);
        x_lo = std::min(x_lo, o.x_m - r), x_hi = std::max(x_hi, o.x_m + r);
        y_lo = std::min(y_lo, o.y_m - r), y_hi = std::max(y_hi, o.y_m + r);
    }
    const double span = std::max({x_hi - x_lo, y_hi - y_lo, 16.0});
    const int depth = std::clamp(static_cast<int>(std::ceil(std::log2(span / 16.0))), 1, 7);
    const dVector3 centre{0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi), 0.0, 0.0};
    const dVector3 extents{x_hi - x_lo + 2.0, y_hi - y_lo + 2.0, 2.0e4, 0.0};
    static_space_ = dQuadTreeSpaceCreate(nullptr, centre, extents, depth);
    dSpaceSetCleanup(static_space_, 0);
    prop_space_ = dSimpleSpaceCreate(nullptr);
    dSpaceSetCleanup(prop_space_, 0);

    try {
        build(world, terrain);
    } catch (...) { // the destructor will not run: free what exists
        built_.clear();
        dSpaceDestroy(prop_space_);
        dSpaceDestroy(static_space_);
        throw;
    }
}

void WorldObjects::build(const WorldSettings& world, const Terrain& terrain) {
    for (std::size_t id = 0; id < objects_.size(); ++id) {
        const WorldObject& o = objects_[id];
        auto b = std::make_unique<Built>();
        b->tag = {ContactOther::object, static_cast<int>(id), -1};
        const bool prop = o.mass_kg > 0.0;
        dSpaceID space = prop ? prop_space_ : static_space_;
        const Vec3 base{o.x_m, o.y_m, terrain.height(o.x_m, o.y_m) + o.z_m};
        b->origin_m = base;
        const core::MassProperties mp = core::solid_mass_properties(o, o.mass_kg);
        // A prop's geoms sit in its centre-of-mass frame; a static object's in its own frame.
        const Vec3 shift = prop ? -1.0 * mp.centre_m : Vec3{};
        b->com_m = mp.centre_m;
        auto convex = [&](const core::ConvexHull& h) {
            const auto faces = outward_faces(h);
            for (const Vec3& p : h.points) b->points.insert(b->points.end(), {p.x + shift.x, p.y + shift.y, p.z + shift.z});
            for (const auto& f : faces) {
                const Vec3 a = h.points[f[0]] + shift, c1 = h.points[f[1]] + shift, c2 = h.points[f[2]] + shift;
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
            dGeomID g = convex(core::cone_hull(o));
            if (prop) b->geoms.push_back(g);
            else at(g, {});
            break;
        }
        case ObjectShape::tree:
            at(dCreateCylinder(space, o.radius_m, o.height_m), {0, 0, 0.5 * o.height_m});
            at(dCreateSphere(space, o.crown_radius_m), {0, 0, o.height_m});
            break;
        case ObjectShape::rock: at(convex(core::rock_hull(o)), {}); break;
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
            b->body = dBodyCreate(world_);
            dMass m;
            dMassSetParameters(&m, o.mass_kg, 0, 0, 0, mp.inertia_kgm2.x, mp.inertia_kgm2.y, mp.inertia_kgm2.z, 0, 0, 0);
            dBodySetMass(b->body, &m);
            dMatrix3 R;
            yaw_rotation(o.yaw_rad, R);
            const Vec3 c = base + rotate(R, mp.centre_m);
            dBodySetPosition(b->body, c.x, c.y, c.z);
            dBodySetRotation(b->body, R);
            for (dGeomID g : b->geoms) dGeomSetBody(g, b->body);
            // Sleep after half a second nearly still; a car's contact wakes it (ODE enables a
            // disabled body joined to an enabled one).
            dBodySetAutoDisableFlag(b->body, 1);
            dBodySetAutoDisableLinearThreshold(b->body, 0.05);  // m/s
            dBodySetAutoDisableAngularThreshold(b->body, 0.1);  // rad/s
            dBodySetAutoDisableSteps(b->body, 0);
            dBodySetAutoDisableTime(b->body, 0.5);               // s
            props_.push_back(static_cast<int>(id));
        }
        for (dGeomID g : b->geoms) dGeomSetData(g, &b->tag);
        built_.push_back(std::move(b));
    }
}

WorldObjects::~WorldObjects() {
    built_.clear();
    dSpaceDestroy(prop_space_);
    dSpaceDestroy(static_space_);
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
    if ((is_wheel(ta) && is_ramp(tb)) || (is_wheel(tb) && is_ramp(ta))) return; // the tyre's own contact
    std::array<dContactGeom, max_contacts_per_pair> raw{};
    const int n = dCollide(a, b, max_contacts_per_pair, raw.data(), sizeof(dContactGeom));
    const ContactMaterial ma = material_of(ta), mb = material_of(tb);
    for (int i = 0; i < n; ++i) log.add(world_, contacts, raw[i], ta, tb, ma, mb);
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

bool aabbs_overlap(const dReal* p, const dReal* q) {
    return p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3] && p[4] <= q[5] && q[4] <= p[5];
}
} // namespace

void WorldObjects::collide_car(dSpaceID car, ContactLog& log, dJointGroupID contacts) const {
    PairContext ctx{this, &log, contacts, [](const PairContext& c, dGeomID a, dGeomID b) {
                        c.self->collide_pair(a, b, *c.log, c.contacts);
                    }};
    if (dSpaceGetNumGeoms(static_space_) > 0)
        dSpaceCollide2(reinterpret_cast<dGeomID>(car), reinterpret_cast<dGeomID>(static_space_), &ctx, &near_callback);
    if (props_.empty()) return;
    dReal box[6];
    dGeomGetAABB(reinterpret_cast<dGeomID>(car), box);
    for (int id : props_) {
        const Built& p = *built_[static_cast<std::size_t>(id)];
        dReal q[6];
        dGeomGetAABB(p.geoms.front(), q);
        if (!aabbs_overlap(box, q)) continue;
        dSpaceCollide2(reinterpret_cast<dGeomID>(car), p.geoms.front(), &ctx, &near_callback);
    }
}

void WorldObjects::collide_props(const Terrain& terrain, ContactLog& log, dJointGroupID contacts) const {
    if (props_.empty()) return;
    PairContext ctx{this, &log, contacts, [](const PairContext& c, dGeomID a, dGeomID b) {
                        c.self->collide_pair(a, b, *c.log, c.contacts);
                    }};
    for (std::size_t i = 0; i < props_.size(); ++i) {
        const Built& p = *built_[static_cast<std::size_t>(props_[i])];
        if (!dBodyIsEnabled(p.body)) continue; // asleep: it rests on what it rested on
        dGeomID g = p.geoms.front();
        collide_pair(g, terrain.geom(), log, contacts);
        if (dSpaceGetNumGeoms(static_space_) > 0)
            dSpaceCollide2(g, reinterpret_cast<dGeomID>(static_space_), &ctx, &near_callback);
        dReal box[6];
        dGeomGetAABB(g, box);
        for (std::size_t j = 0; j < props_.size(); ++j) {
            if (j == i) continue;
            const Built& q = *built_[static_cast<std::size_t>(props_[j])];
            if (j < i && dBodyIsEnabled(q.body)) continue; // that pair was made when q went first
            dReal qb[6];
            dGeomGetAABB(q.geoms.front(), qb);
            if (aabbs_overlap(box, qb)) collide_pair(g, q.geoms.front(), log, contacts);
        }
    }
}

ObjectState WorldObjects::state(int id) const {
    const Built& b = *built_.at(static_cast<std::size_t>(id));
    const WorldObject& o = objects_[static_cast<std::size_t>(id)];
    ObjectState s;
    if (!b.body) {
        s.position_m = b.origin_m;
        s.orientation = {std::cos(0.5 * o.yaw_rad), 0.0, 0.0, std::sin(0.5 * o.yaw_rad)};
        return s;
    }
    const dReal* R = dBodyGetRotation(b.body);
    s.position_m = to_vec(dBodyGetPosition(b.body)) - rotate(R, b.com_m);
    const dReal* q = dBodyGetQuaternion(b.body);
    s.orientation = {q[0], q[1], q[2], q[3]};
    s.velocity_m_s = to_vec(dBodyGetLinearVel(b.body));
    s.dynamic = true;
    s.asleep = !dBodyIsEnabled(b.body);
    return s;
}

} // namespace vde::ode
