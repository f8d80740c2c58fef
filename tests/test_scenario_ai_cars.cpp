// AI cars in scenarios (issue 12): [[ai_cars]] entries put traffic, path-following and racing
// cars on the world's roads beside the scripted car, driven by their AI every step of the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "vde/errors.hpp"
#include "support/fixtures.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"
#include "vde/scenario.hpp"

namespace vde {
namespace {

// A plane with a straight road along x and a closed 60 m radius ring road.
WorldSettings roads_world() {
    WorldSettings w = test::plane_world();
    Road straight;
    straight.name = "straight";
    straight.x_m = {-100.0, 1000.0};
    straight.y_m = {0.0, 0.0};
    straight.width_m = 8.0;
    w.roads.push_back(straight);
    Road ring;
    ring.name = "ring";
    ring.closed = true;
    ring.width_m = 10.0;
    for (int k = 0; k < 24; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 24.0;
        ring.x_m.push_back(60.0 * std::cos(a));
        ring.y_m.push_back(300.0 + 60.0 * std::sin(a));
    }
    w.roads.push_back(ring);
    return w;
}

// The scripted Mini parked with its brake on across the straight road at x = 300.
Scenario parked_mini_scenario(double duration_s) {
    Scenario sc;
    sc.name = "ai test";
    sc.duration_s = duration_s;
    const VehicleSettings mini = test::shipped_vehicle("mini_cooper");
    sc.start.position = {300.0 - mini.body.cg_position_m.x, 0.0, 0.0};
    InputKeyframe brake;
    brake.brake = 1.0;
    sc.keyframes.push_back(brake);
    return sc;
}

ScenarioAiCar traffic_car(double station_m, double speed_kmh) {
    ScenarioAiCar a;
    a.vehicle_path = test::repo_path("vehicles/corvette_c5.toml");
    a.driver = ScenarioAiDriver::traffic;
    a.road = "straight";
    a.start_station_m = station_m;
    a.speed_kmh = speed_kmh;
    return a;
}

TEST(ScenarioAiCars, ATrafficCarStopsBehindTheParkedScriptedCarAtTheJamDistance) {
    Scenario sc = parked_mini_scenario(60.0);
    sc.ai_cars.push_back(traffic_car(50.0, 50.0)); // x = -50, 350 m behind the Mini's CG
    const VehicleSettings mini = test::shipped_vehicle("mini_cooper");
    const RunSummary s = run_scenario(sc, mini, roads_world());
    ASSERT_EQ(s.ai_cars.size(), 1u);
    const AiCarSummary& a = s.ai_cars[0];
    const VehicleSettings vette = test::shipped_vehicle("corvette_c5");
    const double vette_front = vette.front_axle().position_x_m + vette.body.front_overhang_m - vette.body.cg_position_m.x;
    const double mini_rear =
        mini.body.cg_position_m.x - (mini.front_axle().position_x_m + mini.body.front_overhang_m - mini.body.length_m);
    const double gap = s.final_position_m.x - mini_rear - (a.final_position_m.x + vette_front);
    std::printf("traffic car: max %.1f km/h, stopped %.3f m behind the Mini (s0 %.1f m), lane offset %.3f m\n",
                a.max_speed_kmh, gap, IdmSettings{}.min_gap_m, a.max_lane_offset_m);
    EXPECT_EQ(a.vehicle_name, vette.name);
    // The IDM's free-road acceleration a·(1 − (v/v0)⁴) nears v0 only slowly, and it brakes for
    // the Mini some 100 m out: it gets within 15 % of its desired speed.
    EXPECT_GT(a.max_speed_kmh, 0.85 * 50.0);
    EXPECT_LT(a.max_speed_kmh, 50.0 * 1.05);   // and no faster than it
    EXPECT_LT(a.final_speed_kmh, 0.05 * 3.6);  // stopped
    EXPECT_NEAR(gap, IdmSettings{}.min_gap_m, 0.5);
    EXPECT_EQ(a.car_contacts, 0);
    EXPECT_EQ(s.car_contacts, 0);
    EXPECT_LT(a.max_lane_offset_m, 0.5);
}

TEST(ScenarioAiCars, APathCarAndARacingCarLapTheRingOnTheRoad) {
    Scenario sc = parked_mini_scenario(40.0);
    ScenarioAiCar path;
    path.vehicle_path = test::repo_path("vehicles/audi_tt.toml");
    path.driver = ScenarioAiDriver::path;
    path.road = "ring";
    path.lane_offset_m = 2.0;
    path.speed_kmh = 60.0;
    path.limit_fraction = 0.6;
    ScenarioAiCar racer;
    racer.vehicle_path = test::repo_path("vehicles/corvette_c5.toml");
    racer.driver = ScenarioAiDriver::racing;
    racer.road = "ring";
    racer.start_station_m = 180.0; // half a lap on
    racer.limit_fraction = 0.7;
    sc.ai_cars = {path, racer};
    const RunSummary s = run_scenario(sc, test::shipped_vehicle("mini_cooper"), roads_world());
    ASSERT_EQ(s.ai_cars.size(), 2u);
    const double ring_length = 2.0 * std::numbers::pi * 60.0;
    for (const AiCarSummary& a : s.ai_cars) {
        std::printf("%s: %.0f m in 40 s, max %.1f km/h, largest lane offset %.2f m\n", a.vehicle_name.c_str(),
                    a.distance_m, a.max_speed_kmh, a.max_lane_offset_m);
        EXPECT_GT(a.distance_m, ring_length); // more than a lap
        EXPECT_EQ(a.car_contacts, 0);
    }
    // The path car keeps to its lane within the road; the racing car uses the road's width but
    // never leaves it (half the width is 5 m).
    EXPECT_LT(s.ai_cars[0].max_lane_offset_m, 1.0);
    EXPECT_LT(s.ai_cars[1].max_lane_offset_m, 5.0);
    // The path car's speed cap holds.
    EXPECT_LT(s.ai_cars[0].max_speed_kmh, 60.0 * 1.05);
}

TEST(ScenarioAiCars, ARunWithAiCarsIsBitIdenticalTwice) {
    Scenario sc = parked_mini_scenario(8.0);
    sc.ai_cars = {traffic_car(50.0, 60.0), traffic_car(20.0, 70.0)};
    const VehicleSettings mini = test::shipped_vehicle("mini_cooper");
    const RunSummary a = run_scenario(sc, mini, roads_world());
    const RunSummary b = run_scenario(sc, mini, roads_world());
    ASSERT_EQ(a.ai_cars.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(a.ai_cars[i].distance_m, b.ai_cars[i].distance_m);
        EXPECT_EQ(a.ai_cars[i].final_position_m.x, b.ai_cars[i].final_position_m.x);
        EXPECT_EQ(a.ai_cars[i].final_position_m.y, b.ai_cars[i].final_position_m.y);
    }
    // It moved off: the IDM pulls away at no more than a = 0.73 m/s², so at most a·t²/2 = 23 m.
    EXPECT_GT(a.ai_cars[0].distance_m, 15.0);
}

// A scenario file with one [[ai_cars]] entry made of `entry`'s lines.
std::string scenario_file(const std::string& name, const std::string& entry) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vde_ai_scenario_" + name);
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "s.toml").string();
    std::ofstream f(path);
    f << "vehicle = \"" << test::repo_path("vehicles/mini_cooper.toml") << "\"\n"
      << "world = \"" << test::repo_path("worlds/countryside.toml") << "\"\n"
      << "duration_s = 1.0\n\n[[ai_cars]]\n"
      << entry;
    return path;
}

// `load` fails with a FileError naming a line and a key that ends with `key`, saying `part`.
template <class F> void expect_file_error(F load, const std::string& key, const std::string& part) {
    try {
        load();
        ADD_FAILURE() << "no error for " << key;
    } catch (const FileError& e) {
        EXPECT_GT(e.line(), 0) << e.what();
        EXPECT_FALSE(e.file().empty()) << e.what();
        EXPECT_TRUE(e.key().size() >= key.size() && e.key().compare(e.key().size() - key.size(), key.size(), key) == 0)
            << e.key() << " / " << e.what();
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(ScenarioAiCars, BadEntriesNameTheFileLineAndKey) {
    const std::string car = "vehicle = \"" + test::repo_path("vehicles/corvette_c5.toml") + "\"\n";
    expect_file_error([&] { load_scenario(scenario_file("driver", car + "driver = \"robot\"\nroad = \"loop\"\n")); },
                            "driver", "traffic");
    expect_file_error([&] { load_scenario(scenario_file("unknown", car + "driver = \"path\"\nroad = \"loop\"\nsped_kmh = 5\n")); },
                            "sped_kmh", "");
    expect_file_error(
        [&] { load_scenario(scenario_file("speed", car + "driver = \"traffic\"\nroad = \"loop\"\nspeed_kmh = 900\n")); },
        "speed_kmh", "500");
    expect_file_error(
        [&] { load_scenario(scenario_file("missing", "vehicle = \"nope.toml\"\ndriver = \"path\"\nroad = \"loop\"\n")); },
        "vehicle", "does not exist");
    expect_file_error(
        [&] { load_scenario(scenario_file("racing", car + "driver = \"racing\"\nroad = \"loop\"\nspeed_kmh = 80\n")); },
        "speed_kmh", "limit_fraction");
    // Found when the run meets the world: a road it does not have.
    const Scenario sc = load_scenario(scenario_file("road", car + "driver = \"traffic\"\nroad = \"motorway\"\n"));
    expect_file_error([&] { run_scenario(sc); }, "ai_cars[1].road", "loop");
}

} // namespace
} // namespace vde
