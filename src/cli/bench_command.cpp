// `vde bench`: wall-clock cost of a physics step on the shipped data, against the speed goal.
// Timing belongs here and in tests/benchmarks (Google Benchmark), never in ctest.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"
#include "vde/scenario.hpp"
#include "vde/simulation.hpp"

namespace vde::cli {

namespace {
struct Case {
    const char* name;
    const char* world;
    SolverKind solver;
    int cars;
    double goal_realtime; // the speed goal: simulated seconds per wall second
    bool wood = false;    // 5,000 trees and 200 sleeping props, none within 100 m of the car
};

// Issue 11's broadphase case: a wood and a field of cones far from the car. Laid out on grids
// rather than scattered so the bench needs no world file of its own.
void add_far_objects(WorldSettings& w) {
    w.materials.push_back({"wood", 0.6, 0.0});
    w.materials.push_back({"pvc", 0.6, 0.2});
    for (int i = 0; i < 5000; ++i) {
        WorldObject t;
        t.shape = ObjectShape::tree;
        // The car wanders over x in [-211, 131] m and y in [-4, 262] m in 200 s of this bench
        // (it drives the hills), so the wood fills the south: 100 m from anywhere it goes.
        t.x_m = -396.0 + 8.0 * (i % 100); // 100 columns to 396 m east
        t.y_m = -398.0 + 6.0 * (i / 100); // 50 rows to 104 m south
        t.radius_m = 0.25;
        t.height_m = 5.0;
        t.crown_radius_m = 2.0;
        t.material = 0;
        w.objects.push_back(t);
    }
    for (int i = 0; i < 200; ++i) {
        WorldObject c;
        c.shape = ObjectShape::cone;
        c.x_m = 200.0 + 3.0 * (i % 20);
        c.y_m = -95.0 + 3.0 * (i / 20); // 64 m and more south of the car's path
        c.radius_m = 0.18;
        c.height_m = 0.7;
        c.mass_kg = 4.0;
        c.material = 1;
        w.objects.push_back(c);
    }
}

double measure(const BenchArgs& args, const Case& c) {
    SimulationConfig config;
    config.solver = c.solver;
    WorldSettings world = load_world(args.root + "/" + c.world);
    if (c.wood) add_far_objects(world);
    Simulation sim(world, config);
    const VehicleSettings car = load_vehicle(args.root + "/vehicles/corvette_c5.toml");
    for (int i = 0; i < c.cars; ++i) {
        // Rows of ten, 8 m apart side by side and 15 m apart front to back, on the flat middle.
        const VehicleId id = sim.add_vehicle(car, {{-100.0 - 15.0 * (i / 10), 8.0 * (i % 10), 0.0}, 0.0});
        sim.set_inputs(id, {.throttle = 0.5, .steering = 0.05, .gear = 1, .automatic = true});
    }
    for (int i = 0; i < 500; ++i) sim.step();
    const auto start = std::chrono::steady_clock::now();
    long steps = 0;
    double elapsed = 0.0;
    while (elapsed < args.seconds) {
        for (int i = 0; i < 200; ++i) sim.step();
        steps += 200;
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return elapsed / static_cast<double>(steps);
}
// Issue 12's goal: 100 AI cars on the default world faster than real time. Traffic Corvettes in
// both lanes of the countryside loop, evenly spaced, beside one parked car off the road. The cost
// of a step is the difference of two runs, so that building the world is not counted. Returns
// the wall time per step, s.
double measure_ai_traffic(const BenchArgs& args, int cars) {
    const WorldSettings world = load_world(args.root + "/worlds/countryside.toml");
    const double loop = road_path(world, "loop").length_m();
    Scenario sc;
    sc.name = "bench traffic";
    sc.start.position = {0.0, 150.0, 0.0}; // north of the loop, on the meadow
    InputKeyframe parked;
    parked.brake = 1.0;
    sc.keyframes.push_back(parked);
    const int per_lane = (cars + 1) / 2;
    for (int i = 0; i < cars; ++i) {
        ScenarioAiCar a;
        a.vehicle_path = args.root + "/vehicles/corvette_c5.toml";
        a.road = "loop";
        a.lane_offset_m = i % 2 == 0 ? -2.0 : 2.0;
        a.start_station_m = loop * static_cast<double>(i / 2) / per_lane;
        a.speed_kmh = 50.0;
        sc.ai_cars.push_back(a);
    }
    const VehicleSettings parked_car = load_vehicle(args.root + "/vehicles/mini_cooper.toml");
    auto wall = [&](double duration_s) {
        sc.duration_s = duration_s;
        return run_scenario(sc, parked_car, world).wall_time_s;
    };
    const double short_run = 0.5, long_run = short_run + std::max(1.0, args.seconds);
    return (wall(long_run) - wall(short_run)) / ((long_run - short_run) / sc.step_s);
}

} // namespace

int bench_command(const BenchArgs& args) {
    const Case cases[] = {
        {"1 car, plane, dantzig", "worlds/plane.toml", SolverKind::dantzig, 1, 20.0},
        {"1 car, hills (131k triangles), dantzig", "worlds/hills.toml", SolverKind::dantzig, 1, 20.0},
        {"1 car, hills, quickstep", "worlds/hills.toml", SolverKind::quickstep, 1, 10.0},
        {"4 cars, hills, dantzig", "worlds/hills.toml", SolverKind::dantzig, 4, 5.0},
        {"1 car, hills + 5000 trees, 200 props", "worlds/hills.toml", SolverKind::dantzig, 1, 20.0, true},
        // Issue 12's traffic sizes: faster than real time on one core at 100 cars.
        {"16 cars, hills, dantzig", "worlds/hills.toml", SolverKind::dantzig, 16, 2.0},
        {"100 cars, hills, dantzig", "worlds/hills.toml", SolverKind::dantzig, 100, 1.0},
    };
    std::printf("%-40s %12s %12s %12s %10s\n", "case (2 ms step)", "us/step", "us/car-step", "x realtime", "goal");
    bool all = true;
    double hills_dantzig = 0.0, with_wood = 0.0;
    for (const Case& c : cases) {
        const double per_step = measure(args, c);
        if (c.cars == 1 && c.solver == SolverKind::dantzig && std::string(c.world) == "worlds/hills.toml")
            (c.wood ? with_wood : hills_dantzig) = per_step;
        const double realtime = 0.002 / per_step;
        const bool ok = realtime >= c.goal_realtime;
        all = all && ok;
        std::printf("%-40s %12.1f %12.1f %12.1f %7.0fx %s\n", c.name, per_step * 1e6, per_step * 1e6 / c.cars, realtime,
                    c.goal_realtime, ok ? "ok" : "MISSED");
    }
    // The objects' goal is relative: a wood far away adds at most 10 % to the car's step. A
    // difference of a few per cent drowns in the machine's other load, so the two cases are
    // timed in turn three more times and the fastest of each kept.
    for (int k = 0; k < 3; ++k) {
        hills_dantzig = std::min(hills_dantzig, measure(args, cases[1]));
        with_wood = std::min(with_wood, measure(args, cases[4]));
    }
    {
        const int cars = 100;
        const double per_step = measure_ai_traffic(args, cars), realtime = 0.002 / per_step;
        const bool ok = realtime >= 1.0;
        all = all && ok;
        std::printf("%-40s %12.1f %12.1f %12.1f %7.0fx %s\n", "100 AI traffic cars, countryside loop", per_step * 1e6,
                    per_step * 1e6 / cars, realtime, 1.0, ok ? "ok" : "MISSED");
    }
    const double extra = with_wood / hills_dantzig - 1.0;
    const bool wood_ok = extra <= 0.10;
    all = all && wood_ok;
    std::printf("%-40s %11.1f%% %12s %12s %9s %s\n", "  extra cost of the far objects", 100.0 * extra, "", "", "<= 10%",
                wood_ok ? "ok" : "MISSED");
    return all ? exit_ok : exit_failure;
}

} // namespace vde::cli
