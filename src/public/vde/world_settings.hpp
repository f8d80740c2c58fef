// A world: the terrain a car drives on (worlds/*.toml). Settings only.
#pragma once

#include <string>
#include <vector>

#include "vde/surfaces.hpp"
#include "vde/world_objects.hpp"

namespace vde {

enum class TerrainKind { flat_plane, flat_trimesh, heightmap };

// A fixed, axis-aligned box standing in the world, built in code (world files have none): a kerb,
// the lip of a tilt table. The ODE model collides the cars' wheels and bodies with it; the
// analytic model has no bodywork and refuses a world that has one.
struct FixedBox {
    double centre_x_m = 0.0, centre_y_m = 0.0, centre_z_m = 0.0; // world frame, m
    double size_x_m = 0.0, size_y_m = 0.0, size_z_m = 0.0;       // edge lengths, m
    double friction = 0.0; // Coulomb mu of anything touching it, dimensionless
};

struct WorldSettings {
    std::string name;
    std::string source_path;     // file the settings came from (empty if built in code)
    TerrainKind kind = TerrainKind::flat_plane;
    std::string heightmap;       // greyscale PNG (heightmap only); load_world resolves the file's
                                 // path (relative to the world file) to one usable from the CWD
    double size_x_m = 0.0;       // terrain extent along world x, m (trimesh kinds)
    double size_y_m = 0.0;       // terrain extent along world y, m (trimesh kinds)
    double height_scale_m = 0.0; // height of a white pixel above a black one, m (heightmap only)
    double base_height_m = 0.0;  // height of a black pixel, m
    double grid_spacing_m = 0.0; // flat_trimesh: triangle grid spacing, m
    double gravity_m_s2 = 0.0;   // magnitude of gravity, m/s²
    double air_density_kg_m3 = 0.0; // rho, kg/m³
    double friction_scale = 0.0; // grip of the base surface relative to dry asphalt, dimensionless
                                 // (with a named base_surface it equals that type's grip_scale)
    double body_friction = 0.0;  // bodywork sliding on this ground (a car on its roof or belly), mu, dimensionless
    double slope_grade = 0.0;    // extra rise per run along +x added to every kind, dimensionless
                                 // (files: plane and flat_trimesh; in code: make_slope_world)
    std::vector<FixedBox> fixed_boxes; // code only; empty for every world file
    // Surfaces (vde/surfaces.hpp). All empty: the whole ground is the base surface.
    std::vector<SurfaceType> surfaces;           // [[surfaces]], and those of surfaces_file
    int base_surface = -1;                       // index into surfaces; -1: grip friction_scale, class asphalt
    SurfaceMap surface_map;                      // [surface_map]; image empty: none
    std::vector<SurfacePolygon> surface_polygons; // [[surface_polygons]]
    std::vector<Road> roads;                     // [[roads]]
    std::vector<Material> materials;   // [[materials]]; objects name theirs
    std::vector<WorldObject> objects;  // [[objects]], then every [[scatter]] drawn out (load_world
                                       // expands them, so the list is all there is); ids are indices
};

// A uniform incline, built in code for tests: a flat trimesh tilted about world y so that it
// rises along +x with the given grade (rise / run).
WorldSettings make_slope_world(double grade, double size_m = 400.0);

} // namespace vde
