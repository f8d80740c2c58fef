// vde::run_race: racing drivers on a closed track in one Simulation, timed by a RaceDirector.
// Deterministic: one thread, a fixed step, the cars in grid order.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

RaceResult run_race(const RaceSettings& settings) {
    if (settings.vehicles.empty()) throw std::invalid_argument("run_race: no vehicles");
    if (!settings.track.closed()) throw std::invalid_argument("run_race: the track must be closed");
    if (settings.laps < 1 || settings.laps > 1000) throw std::invalid_argument("run_race: laps must be in [1, 1000]");
    const DrivePath& track = settings.track;
    const std::size_t n = settings.vehicles.size();
    Simulation sim(settings.world, settings.simulation);

    double longest = 0.0;
    for (const VehicleSettings& v : settings.vehicles) longest = std::max(longest, v.body.length_m);
    const double spacing = settings.grid_spacing_m > 0.0 ? settings.grid_spacing_m : longest + 4.0;
    const double column = 0.25 * track.width_m();

    std::vector<VehicleId> ids;
    std::vector<RacingDriver> drivers;
    std::vector<VehicleLimits> limits;
    for (std::size_t i = 0; i < n; ++i) {
        const VehicleSettings& v = settings.vehicles[i];
        // Two columns behind the start line (station 0), the second half a row further back.
        const double station = -spacing * (static_cast<double>(i / 2) + 1.0) - 0.5 * spacing * static_cast<double>(i % 2);
        const double lateral = i % 2 == 0 ? column : -column;
        const PlanePoint c = track.point_at(station);
        const double h = track.heading_at(station);
        const double cx = c.x_m - lateral * std::sin(h), cy = c.y_m + lateral * std::cos(h);
        // add_vehicle places the vehicle-frame origin; put the CG on the grid slot.
        const double ox = v.body.cg_position_m.x * std::cos(h) - v.body.cg_position_m.y * std::sin(h);
        const double oy = v.body.cg_position_m.x * std::sin(h) + v.body.cg_position_m.y * std::cos(h);
        ids.push_back(sim.add_vehicle(v, Pose{{cx - ox, cy - oy, 0.0}, h}));
        drivers.emplace_back(track, v, settings.world, settings.driver);
        limits.push_back(vehicle_limits(v, settings.world));
    }
    RaceDirector director(track, static_cast<int>(n), settings.laps);
    const double max_time = settings.max_time_s > 0.0 ? settings.max_time_s : settings.laps * track.length_m() / 3.0 + 60.0;

    std::vector<VehicleState> states(n);
    std::vector<PlanePoint> positions(n);
    std::vector<double> yaws(n);
    std::vector<PathObstacle> all(n), others;
    auto observe = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            states[i] = sim.state(ids[i]);
            positions[i] = {states[i].position.x, states[i].position.y};
            yaws[i] = vehicle_yaw(states[i]);
            all[i] = {positions[i], states[i].forward_speed_m_s, yaws[i], limits[i].rear_m, limits[i].half_width_m};
        }
        director.update(sim.time(), positions, yaws);
    };
    observe();
    while (!director.all_finished() && sim.time() < max_time) {
        for (std::size_t i = 0; i < n; ++i) {
            others.clear();
            for (std::size_t k = 0; k < n; ++k)
                if (k != i) others.push_back(all[k]);
            sim.set_inputs(ids[i], drivers[i].drive(states[i], sim.step_size(), others));
        }
        sim.step();
        for (const CollisionEvent& e : sim.collision_events()) {
            if (e.other != ContactOther::vehicle || !e.began) continue;
            const auto a = std::find(ids.begin(), ids.end(), e.vehicle), b = std::find(ids.begin(), ids.end(), e.other_id);
            if (a == ids.end() || b == ids.end()) continue;
            director.add_contact(sim.time(), static_cast<int>(a - ids.begin()), static_cast<int>(b - ids.begin()), e.impulse_n_s);
        }
        observe();
    }

    RaceResult r;
    r.cars = director.results();
    for (std::size_t i = 0; i < n; ++i) r.cars[i].name = settings.vehicles[i].name;
    r.incidents = director.incidents();
    std::stable_sort(r.incidents.begin(), r.incidents.end(),
                     [](const RaceIncident& a, const RaceIncident& b) { return a.time_s < b.time_s; });
    r.duration_s = sim.time();
    r.track_length_m = track.length_m();
    r.laps = settings.laps;
    return r;
}

} // namespace vde
