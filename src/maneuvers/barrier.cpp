// barrier: a full-width frontal impact into a rigid wall at a set speed, as NCAP runs it (56 km/h):
// the car rolls into the wall at that speed, gear in neutral, and the metrics describe the crush
// and the deceleration pulse (docs/maneuvers.md, docs/crash.md). ODE only.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "maneuvers/maneuver_runs.hpp"
#include "maneuvers/units.hpp"

namespace vde::maneuvers {

namespace {
constexpr double settle_s = 0.5;    // the placed car settles on its springs first
constexpr double gap_m = 1.0;       // nose to wall when the run starts
constexpr double wall_thickness_m = 2.0;
constexpr double wall_height_m = 2.0;
constexpr double max_run_s = 5.0;
constexpr double quiet_after_s = 0.1; // the pulse has ended once the wall has pushed nothing for this long
} // namespace

ManeuverResult run_barrier(const VehicleSettings& v, const ManeuverOptions& o) {
    if (o.model != Model::ode)
        throw std::invalid_argument("barrier: the analytic model has no bodywork to crush; use the ODE model");
    WorldSettings w = o.world ? *o.world : test_track();
    const double x_face = 50.0;
    w.materials.push_back({"barrier concrete", 0.8, 0.0});
    WorldObject wall;
    wall.shape = ObjectShape::box;
    wall.name = "barrier";
    wall.x_m = x_face + 0.5 * wall_thickness_m;
    wall.size_x_m = wall_thickness_m;
    wall.size_y_m = std::max(10.0, 4.0 * v.body.width_m);
    wall.size_z_m = wall_height_m;
    wall.material = static_cast<int>(w.materials.size()) - 1;
    w.objects.push_back(wall);
    SimulationConfig cfg = o.simulation;
    cfg.model = Model::ode;
    cfg.collision_event_impulse_n_s = 0.0; // every contact with the wall
    Simulation sim(w, cfg);
    const double nose_x = v.front_axle().position_x_m + v.body.front_overhang_m; // vehicle frame
    const VehicleId car = sim.add_vehicle(v, {{x_face - gap_m - nose_x - 20.0, 0.0, 0.0}, 0.0});
    while (sim.time() < settle_s) sim.step();
    const double speed = o.barrier_speed_kmh * kmh;
    sim.teleport(car, {{x_face - gap_m - nose_x, 0.0, 0.0}, 0.0}, speed);
    sim.set_inputs(car, {.gear = 0});
    const double m = v.body.curb_mass_kg;
    double v_in = 0.0, t_first = -1.0, t_last = -1.0, peak = 0.0;
    const double start = sim.time();
    while (sim.time() < start + max_run_s) {
        const double vx = sim.state(car).velocity.x;
        sim.step();
        double push = 0.0; // the wall's force on the car along x this step, N
        for (const CollisionEvent& e : sim.collision_events())
            if (e.other == ContactOther::object) push += -e.impulse_vector_n_s.x / sim.step_size();
        if (push > 0.0) {
            if (t_first < 0.0) {
                t_first = sim.time() - sim.step_size();
                v_in = vx;
            }
            t_last = sim.time();
            peak = std::max(peak, push);
        }
        if (t_first >= 0.0 && sim.time() > t_last + quiet_after_s) break;
    }
    if (t_first < 0.0) throw std::runtime_error("barrier: the car never reached the wall");
    const VehicleState s = sim.state(car);
    double deepest = 0.0, residual = 0.0;
    for (const CrushState& c : s.crush) {
        deepest = std::max(deepest, c.deepest_m);
        residual = std::max(residual, c.residual_m);
    }
    const double pulse = t_last - t_first;
    ManeuverResult r;
    r.simulated_s = sim.time();
    add_metric(r, "impact_speed_kmh", v_in / kmh);
    add_metric(r, "max_crush_m", deepest);
    add_metric(r, "residual_crush_m", residual);
    add_metric(r, "pulse_duration_s", pulse);
    add_metric(r, "peak_decel_g", peak / (m * standard_gravity));
    add_metric(r, "mean_decel_g", (v_in - s.velocity.x) / pulse / standard_gravity);
    add_metric(r, "rebound_speed_kmh", std::max(0.0, -s.velocity.x) / kmh);
    if (s.crush.empty()) r.notes.push_back("the vehicle file has no [[crush_zones]]: a rigid body, nothing crushes");
    return r;
}

} // namespace vde::maneuvers
