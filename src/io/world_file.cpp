// worlds/*.toml: see docs/world-format.md for the schema.
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/height_grid.hpp"
#include "core/terrain_budget.hpp"
#include "io/toml_overrides.hpp"
#include "io/toml_reader.hpp"
#include "io/world_objects_file.hpp"
#include "io/world_ranges.hpp"
#include "vde/files.hpp"

namespace vde {

namespace {

namespace world_range = io::world_range;

struct KindInfo {
    const char* name;
    TerrainKind kind;
    std::vector<std::string> keys; // [terrain] keys besides `kind`
};

const std::vector<KindInfo>& kinds() {
    static const std::vector<KindInfo> k = {
        {"plane", TerrainKind::flat_plane, {"base_height_m", "slope_grade"}},
        {"flat_trimesh",
         TerrainKind::flat_trimesh,
         {"size_x_m", "size_y_m", "grid_spacing_m", "base_height_m", "slope_grade"}},
        {"heightmap",
         TerrainKind::heightmap,
         {"heightmap", "size_x_m", "size_y_m", "height_scale_m", "base_height_m"}},
    };
    return k;
}

std::string format_number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// A key that another kind uses is most likely left over from editing the kind; say so rather
// than calling it a typo.
void reject_other_kinds_keys(const io::TableReader& t, const KindInfo& chosen) {
    for (const auto& other : kinds()) {
        for (const auto& key : other.keys) {
            if (!t.has(key)) continue;
            if (std::find(chosen.keys.begin(), chosen.keys.end(), key) != chosen.keys.end()) continue;
            std::string owners;
            for (const auto& o : kinds())
                if (std::find(o.keys.begin(), o.keys.end(), key) != o.keys.end())
                    owners += (owners.empty() ? "\"" : ", \"") + std::string(o.name) + "\"";
            t.fail(key,
                   std::string("unknown key for kind \"") + chosen.name + "\": it belongs to kind " + owners);
        }
    }
}

double number(io::TableReader& t, const std::string& key, const io::world_range::Range& r) {
    return t.number(key, r.lo, r.hi, r.what);
}

} // namespace

WorldSettings load_world(const std::string& path) { return load_world(path, {}); }

WorldSettings load_world(const std::string& path, const FileOverrides& overrides) {
    toml::table doc = io::parse_toml_file(path);
    io::apply_overrides(doc, path, overrides);
    io::TableReader top(doc, path, "");
    WorldSettings w;
    w.source_path = path;

    w.name = top.string("name");
    if (w.name.empty()) top.fail("name", "expected a non-empty name");

    io::TableReader t = top.table("terrain");
    std::vector<std::string> names;
    for (const auto& k : kinds()) names.emplace_back(k.name);
    const std::string kind_name = t.choice("kind", names);
    const KindInfo& kind =
        *std::find_if(kinds().begin(), kinds().end(), [&](const KindInfo& k) { return kind_name == k.name; });
    w.kind = kind.kind;
    reject_other_kinds_keys(t, kind);

    w.base_height_m = number(t, "base_height_m", world_range::base_height);
    if (w.kind != TerrainKind::flat_plane) {
        w.size_x_m = number(t, "size_x_m", world_range::size);
        w.size_y_m = number(t, "size_y_m", world_range::size);
    }
    if (w.kind != TerrainKind::heightmap) {
        // A heightmap already says what shape it is; the flat kinds may be tilted.
        w.slope_grade = number(t, "slope_grade", world_range::slope_grade);
    }
    if (w.kind == TerrainKind::flat_trimesh) {
        w.grid_spacing_m = number(t, "grid_spacing_m", world_range::grid_spacing);
        if (w.grid_spacing_m > std::min(w.size_x_m, w.size_y_m))
            t.fail("grid_spacing_m", "expected a spacing no larger than the terrain (" +
                                         format_number(std::min(w.size_x_m, w.size_y_m)) + " m)");
        const int max_cells = core::max_grid_vertices_per_side - 1;
        if (std::max(w.size_x_m, w.size_y_m) / w.grid_spacing_m > max_cells + 0.5)
            t.fail("grid_spacing_m",
                   "too fine: at most " + std::to_string(max_cells) + " cells along a side (size / spacing)");
        // Before anything is built: the largest grid above would need 5.9 GB.
        const std::string budget =
            core::terrain_budget_problem(core::flat_grid_triangles(w.size_x_m, w.size_y_m, w.grid_spacing_m));
        if (!budget.empty()) t.fail("grid_spacing_m", budget + "; use a coarser spacing or a smaller terrain");
    }
    if (w.kind == TerrainKind::heightmap) {
        w.height_scale_m = number(t, "height_scale_m", world_range::height_scale);
        std::string image = t.string("heightmap");
        if (image.empty())
            t.fail("heightmap", "expected the path of a greyscale PNG, relative to the world file");
        std::filesystem::path p(image);
        if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
        w.heightmap = p.lexically_normal().string();
        // Decode it now: a broken image should point at this file and line, not surface later
        // when the terrain is built.
        try {
            (void)core::load_grey_png(w.heightmap); // also bounds the terrain's triangle count
        } catch (const std::runtime_error& e) {
            t.fail("heightmap",
                   "cannot load the heightmap image '" + w.heightmap + "': " + e.what() +
                       "; expected an 8- or 16-bit greyscale PNG, path relative to the world file");
        }
    }
    t.finish();

    io::TableReader env = top.table("environment");
    w.gravity_m_s2 = number(env, "gravity_m_s2", world_range::gravity);
    w.air_density_kg_m3 = number(env, "air_density_kg_m3", world_range::air_density);
    w.friction_scale = number(env, "friction_scale", world_range::friction_scale);
    w.body_friction = number(env, "body_friction", world_range::body_friction);
    env.finish();

    io::read_world_objects(top, path, w);
    top.finish();
    return w;
}

} // namespace vde
