// Shared test fixtures: the shipped vehicle files and simple worlds built in code.
#pragma once

#include <string>

#include "vde/files.hpp"
#include "vde/simulation.hpp"

namespace vde::test {

inline std::string repo_path(const std::string& relative) { return std::string(VDE_SOURCE_DIR) + "/" + relative; }

inline VehicleSettings shipped_vehicle(const std::string& name) {
    return load_vehicle(repo_path("vehicles/" + name + ".toml"));
}

// Standard air and gravity (ISA sea level), dry asphalt.
inline WorldSettings with_standard_environment(WorldSettings w) {
    w.gravity_m_s2 = 9.81;
    w.air_density_kg_m3 = 1.225;
    w.friction_scale = 1.0;
    w.body_friction = 0.5;   // painted steel and plastic on asphalt
    return w;
}

inline WorldSettings plane_world() {
    WorldSettings w;
    w.name = "test plane";
    w.kind = TerrainKind::flat_plane;
    return with_standard_environment(w);
}

inline WorldSettings flat_trimesh_world(double size_x_m = 3000.0, double size_y_m = 200.0, double spacing_m = 4.0) {
    WorldSettings w;
    w.name = "test flat trimesh";
    w.kind = TerrainKind::flat_trimesh;
    w.size_x_m = size_x_m;
    w.size_y_m = size_y_m;
    w.grid_spacing_m = spacing_m;
    return with_standard_environment(w);
}

inline WorldSettings slope_world(double grade) { return with_standard_environment(make_slope_world(grade)); }

// A concrete wall (friction 0.8, no bounce) across the x axis on the plane: its near face at
// x_face_m, thickness_m thick, 20 m wide and 2 m high.
inline WorldSettings wall_world(double x_face_m, double thickness_m) {
    WorldSettings w = plane_world();
    w.materials.push_back({"concrete", 0.8, 0.0});
    WorldObject wall;
    wall.shape = ObjectShape::box;
    wall.x_m = x_face_m + 0.5 * thickness_m;
    wall.size_x_m = thickness_m;
    wall.size_y_m = 20.0;
    wall.size_z_m = 2.0;
    wall.material = 0;
    w.objects.push_back(wall);
    return w;
}

// Steps until the time reaches t_s.
inline void run_until(Simulation& sim, double t_s) {
    while (sim.time() < t_s - 0.5 * sim.step_size()) sim.step();
}

} // namespace vde::test
