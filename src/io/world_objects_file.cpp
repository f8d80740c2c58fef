#include "io/world_objects_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/collision_mesh.hpp"
#include "core/object_scatter.hpp"
#include "io/world_ranges.hpp"

namespace vde::io {

namespace {

namespace wr = world_range;

struct ShapeInfo {
    ObjectShape shape;
    const char* name;
    std::vector<std::string> keys; // the shape's own size keys
    bool can_move;                 // may be a dynamic prop (mass_kg)
};

const std::vector<ShapeInfo>& shapes() {
    static const std::vector<ShapeInfo> s = {
        {ObjectShape::box, "box", {"size_x_m", "size_y_m", "size_z_m"}, true},
        {ObjectShape::cylinder, "cylinder", {"radius_m", "height_m"}, true},
        {ObjectShape::sphere, "sphere", {"radius_m"}, true},
        {ObjectShape::cone, "cone", {"radius_m", "height_m"}, true},
        {ObjectShape::tree, "tree", {"radius_m", "height_m", "crown_radius_m"}, false},
        {ObjectShape::rock, "rock", {"size_x_m", "size_y_m", "size_z_m"}, false},
        {ObjectShape::ramp, "ramp", {"size_x_m", "size_y_m", "size_z_m"}, false},
        {ObjectShape::mesh, "mesh", {"mesh", "mesh_scale"}, false},
    };
    return s;
}

double number(TableReader& t, const std::string& key, const wr::Range& r) { return t.number(key, r.lo, r.hi, r.what); }

int material_index(TableReader& t, const std::vector<Material>& materials) {
    const std::string name = t.string("material");
    for (std::size_t k = 0; k < materials.size(); ++k)
        if (materials[k].name == name) return static_cast<int>(k);
    std::string list;
    for (const auto& m : materials) list += (list.empty() ? "\"" : ", \"") + m.name + "\"";
    t.fail("material", "unknown material \"" + name + "\": expected one of the file's [[materials]]" +
                           (list.empty() ? std::string(" (it has none)") : ": " + list));
}

// The keys every object has besides its place; `placed` is false for a scatter's prototype.
WorldObject read_shape(TableReader& t, const std::string& world_path, const WorldSettings& w, bool placed) {
    WorldObject o;
    std::vector<std::string> names;
    for (const auto& s : shapes()) names.emplace_back(s.name);
    const std::string shape = t.choice("shape", names);
    const ShapeInfo& info = *std::find_if(shapes().begin(), shapes().end(), [&](const ShapeInfo& s) { return shape == s.name; });
    o.shape = info.shape;
    // Keys of another shape are most likely left over from changing the shape: say so.
    for (const auto& other : shapes())
        for (const auto& key : other.keys)
            if (t.has(key) && std::find(info.keys.begin(), info.keys.end(), key) == info.keys.end())
                t.fail(key, "unknown key for shape \"" + shape + "\" (it belongs to other shapes, e.g. \"" + other.name + "\")");
    if (auto name = t.optional_string("name")) o.name = *name;
    if (placed) {
        o.x_m = number(t, "x_m", wr::object_place);
        o.y_m = number(t, "y_m", wr::object_place);
        o.yaw_rad = t.optional_number("yaw_deg", wr::object_yaw_deg.lo, wr::object_yaw_deg.hi, wr::object_yaw_deg.what)
                        .value_or(0.0) * std::numbers::pi / 180.0;
    } else {
        for (const char* key : {"x_m", "y_m", "yaw_deg"})
            if (t.has(key)) t.fail(key, "a scatter draws each object's position and heading: give region_m instead");
    }
    o.z_m = t.optional_number("z_m", wr::object_lift.lo, wr::object_lift.hi, wr::object_lift.what).value_or(0.0);
    for (const auto& key : info.keys) {
        if (key == "mesh") {
            const std::string file = t.string("mesh");
            std::filesystem::path p(file);
            if (p.is_relative()) p = std::filesystem::path(world_path).parent_path() / p;
            o.mesh = p.lexically_normal().string();
            std::error_code ec;
            if (!std::filesystem::is_regular_file(o.mesh, ec))
                t.fail("mesh", "cannot find the mesh file '" + o.mesh + "': expected an OBJ, glTF or FBX file, path relative to the world file");
        } else if (key == "mesh_scale") {
            o.mesh_scale = t.optional_number("mesh_scale", wr::mesh_scale.lo, wr::mesh_scale.hi, wr::mesh_scale.what).value_or(1.0);
            // Read it now, so a broken file points at this line rather than failing when the world is built.
            try {
                (void)core::load_collision_mesh(o.mesh, o.mesh_scale);
            } catch (const std::runtime_error& e) {
                t.fail("mesh", "cannot read the mesh '" + o.mesh + "': " + e.what() +
                                   "; expected an OBJ, glTF or FBX file with triangles (z up, model units times mesh_scale in m)");
            }
        } else if (key == "radius_m" || key == "crown_radius_m") {
            (key == "radius_m" ? o.radius_m : o.crown_radius_m) = number(t, key, wr::object_radius);
        } else {
            const double v = number(t, key, wr::object_size);
            if (key == "size_x_m") o.size_x_m = v;
            else if (key == "size_y_m") o.size_y_m = v;
            else if (key == "size_z_m") o.size_z_m = v;
            else o.height_m = v;
        }
    }
    o.material = material_index(t, w.materials);
    if (t.has("mass_kg")) {
        if (!info.can_move)
            t.fail("mass_kg", "a " + shape + " is always static: only box, cylinder, sphere and cone props can move");
        o.mass_kg = number(t, "mass_kg", wr::prop_mass);
    }
    return o;
}

} // namespace

const char* shape_name(ObjectShape s) {
    for (const auto& i : shapes())
        if (i.shape == s) return i.name;
    return "?";
}

void read_world_objects(TableReader& top, const std::string& world_path, WorldSettings& w) {
    if (top.has("materials"))
        for (TableReader& t : top.tables("materials")) {
            Material m;
            m.name = t.string("name");
            if (m.name.empty()) t.fail("name", "expected a non-empty material name");
            for (const auto& other : w.materials)
                if (other.name == m.name) t.fail("name", "material \"" + m.name + "\" is defined twice");
            m.friction = number(t, "friction", wr::material_friction);
            m.restitution = number(t, "restitution", wr::restitution);
            t.finish();
            w.materials.push_back(m);
        }
    if (top.has("objects"))
        for (TableReader& t : top.tables("objects")) {
            w.objects.push_back(read_shape(t, world_path, w, true));
            t.finish();
        }
    if (top.has("scatter"))
        for (TableReader& t : top.tables("scatter")) {
            ObjectScatter s;
            s.prototype = read_shape(t, world_path, w, false);
            const std::vector<double> r = t.numbers("region_m", 4, wr::object_place.lo, wr::object_place.hi, wr::object_place.what);
            if (r.size() != 4) t.fail("region_m", "expected 4 numbers [x_min, y_min, x_max, y_max], m");
            s.x_min_m = r[0];
            s.y_min_m = r[1];
            s.x_max_m = r[2];
            s.y_max_m = r[3];
            if (!(s.x_max_m > s.x_min_m && s.y_max_m > s.y_min_m))
                t.fail("region_m", "expected x_max > x_min and y_max > y_min");
            s.density_per_ha = number(t, "density_per_ha", wr::scatter_density);
            s.size_jitter = number(t, "size_jitter", wr::size_jitter);
            s.keep_out_m = number(t, "keep_out_m", wr::keep_out);
            s.seed = static_cast<std::uint32_t>(t.integer("seed", 0, 2147483647, "a seed, a non-negative integer"));
            const long long n = core::scatter_candidates(s);
            if (n + static_cast<long long>(w.objects.size()) > wr::max_objects)
                t.fail("density_per_ha", "this scatter draws " + std::to_string(n) + " objects; a world holds at most " +
                                             std::to_string(wr::max_objects) + " in all");
            t.finish();
            for (const WorldObject& o : core::scatter_objects(s)) w.objects.push_back(o);
        }
    if (static_cast<long long>(w.objects.size()) > wr::max_objects)
        top.fail("objects", "at most " + std::to_string(wr::max_objects) + " objects in a world");
}

} // namespace vde::io
