// Crash damage that matters to driving ([damage], vde::DamageSettings, issue 13): a kerb strike
// bends a wheel by the file's law and the car then pulls by the curvature the bicycle model gives
// for that toe; a flat tyre rolls on a smaller radius and drags by its rolling resistance; a
// broken steering arm leaves its wheel straight; a front crush past the file's depths sends the
// engine into limp mode and then seizes it; repair undoes it all and a teleport keeps it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include "support/fixtures.hpp"
#include "support/file_errors.hpp"
#include "support/temp_dir.hpp"
#include "vde/errors.hpp"

namespace vde {
namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double kerb_height_m = 0.06; // below the Corvette's 0.11 m ride height: only a tyre meets it
// Slow enough that hard braking from the strike stops the car before its rear wheel gets there.
constexpr double strike_speed_m_s = 6.0;

// A concrete kerb block (friction 0.8) in front of the left front wheel of a car placed at the
// origin heading +x: 0.5 m long, 0.5 m wide, its near face at x = 2 m.
WorldSettings kerb_world(const VehicleSettings& v) {
    WorldSettings w = test::plane_world();
    w.materials.push_back({"concrete", 0.8, 0.0});
    WorldObject kerb;
    kerb.shape = ObjectShape::box;
    kerb.x_m = 2.25;
    kerb.y_m = 0.5 * v.front_axle().track_m;
    kerb.size_x_m = 0.5;
    kerb.size_y_m = 0.5;
    kerb.size_z_m = kerb_height_m;
    w.objects.push_back(kerb);
    return w;
}

// Every contact is an event, so the test sees each step's impulse on the wheel.
SimulationConfig every_contact() {
    SimulationConfig c;
    c.collision_event_impulse_n_s = 0.0;
    return c;
}

// The Corvette with only the effects a test asks for.
VehicleSettings corvette_without_damage() {
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.damage = DamageSettings{};
    v.aids.abs = true;
    return v;
}

struct Strike {
    // Each of wheel 0's contact episodes: the largest |ΣJ| it reached, N·s, and ΣJ then
    // (vehicle frame; the car drives along world x, so it is the world's).
    std::vector<double> peaks_n_s;
    std::vector<Vec3> at_peak;
};

// Rolls the car's left front wheel into the kerb at speed (neutral, no brake), brakes hard from
// the first touch, and stops before the rear wheel reaches the kerb.
Strike kerb_strike(Simulation& sim, VehicleId car, double speed_m_s) {
    test::run_until(sim, 0.5);
    sim.teleport(car, {{0, 0, 0}, 0.0}, speed_m_s);
    sim.set_inputs(car, {.gear = 0});
    Strike s;
    Vec3 sum;
    double peak = 0.0;
    Vec3 at;
    bool touching = false;
    auto close = [&] {
        s.peaks_n_s.push_back(peak);
        s.at_peak.push_back(at);
        sum = at = {};
        peak = 0.0;
    };
    for (int i = 0; i < 2000; ++i) {
        sim.step();
        bool now = false;
        for (const CollisionEvent& e : sim.collision_events()) {
            EXPECT_FALSE(e.vehicle == car && e.vehicle_part == 2) << "the rear wheel reached the kerb";
            if (e.vehicle != car || e.vehicle_part != 0 || e.other != ContactOther::object) continue;
            now = true;
            sum = {sum.x + e.impulse_vector_n_s.x, sum.y + e.impulse_vector_n_s.y, sum.z + e.impulse_vector_n_s.z};
        }
        const double j = std::sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
        if (j > peak) {
            peak = j;
            at = sum;
        }
        if (now) sim.set_inputs(car, {.brake = 1.0, .gear = 0});
        if (touching && !now) close();
        touching = now;
        if (!s.peaks_n_s.empty() && std::abs(sim.state(car).forward_speed_m_s) < 0.01) break;
    }
    if (touching) close();
    return s;
}

// Away from the kerb on open ground, at rest or rolling straight ahead.
void to_open_ground(Simulation& sim, VehicleId car, double speed_m_s) {
    sim.teleport(car, {{60.0, 0.0, 0.0}, 0.0}, speed_m_s);
}

TEST(Damage, AKerbStrikeBendsTheWheelByTheFileLaw) {
    VehicleSettings v = corvette_without_damage();
    v.damage.wheel_bend_impulse_n_s = 100.0;
    v.damage.toe_deg_per_kn_s = 2.0;
    v.damage.max_toe_deg = 10.0;
    v.damage.camber_deg_per_kn_s = 1.0;
    v.damage.max_camber_deg = 10.0;
    Simulation sim(kerb_world(v), every_contact());
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    const Strike s = kerb_strike(sim, car, strike_speed_m_s);
    ASSERT_FALSE(s.peaks_n_s.empty());
    // Each episode bends on by rate·(peak |ΣJ| − J0), in ΣJ's direction at the peak: pushed back, the wheel toes out (the left
    // one's front turns left, positive); pushed across at the tread, its top leans against the
    // push (straight on, inwards: the left one's top to the right, negative).
    double toe = 0.0, camber = 0.0;
    const double j0 = v.damage.wheel_bend_impulse_n_s;
    for (std::size_t k = 0; k < s.peaks_n_s.size(); ++k) {
        const double j = s.peaks_n_s[k];
        const Vec3 d = s.at_peak[k];
        std::printf("kerb hit on the left front wheel: peak %.1f N·s (%.0f, %.0f, %.0f)\n", j, d.x, d.y, d.z);
        if (j <= j0) continue;
        const double toe_sign = d.x > 0.05 * j ? -1.0 : 1.0;
        const double camber_sign = std::abs(d.y) > 0.05 * j ? (d.y > 0 ? -1.0 : 1.0) : -1.0;
        toe += toe_sign * v.damage.toe_deg_per_kn_s * deg * 1e-3 * (j - j0);
        camber += camber_sign * v.damage.camber_deg_per_kn_s * deg * 1e-3 * (j - j0);
    }
    ASSERT_GT(toe, 0.1 * deg) << "the strike should bend the wheel";
    const VehicleState st = sim.state(car);
    // The model sums the impulses in the car's frame, this test in the world's; the car turns by
    // well under a degree during the strike, so the two |ΣJ| agree within 0.5 %.
    EXPECT_NEAR(st.wheels[0].toe_offset_rad, toe, 0.005 * std::abs(toe));
    EXPECT_NEAR(st.wheels[0].camber_offset_rad, camber, 0.005 * std::abs(camber));
    for (std::size_t k = 1; k < st.wheels.size(); ++k) EXPECT_EQ(st.wheels[k].toe_offset_rad, 0.0) << k;
    // The bent wheel stands at its toe with the steering straight: the hinge2 holds it there.
    sim.set_inputs(car, {.gear = 0});
    to_open_ground(sim, car, 0.0);
    test::run_until(sim, sim.time() + 0.5);
    EXPECT_NEAR(sim.state(car).wheels[0].steer_rad, st.wheels[0].toe_offset_rad, 2e-3);
    EXPECT_NEAR(sim.state(car).wheels[1].steer_rad, 0.0, 2e-3);
}

TEST(Damage, ABentCamberSteersTheWheelByItsThrustRatio) {
    // Camber thrust as an equivalent slip angle: a wheel leaning by γ is held at a road-wheel
    // angle of ratio·γ (here a camber-only bend with the largest ratio the file allows).
    VehicleSettings v = corvette_without_damage();
    v.damage.wheel_bend_impulse_n_s = 100.0;
    v.damage.camber_deg_per_kn_s = 5.0;
    v.damage.max_camber_deg = 10.0;
    v.damage.camber_thrust_ratio = 1.0;
    Simulation sim(kerb_world(v), every_contact());
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    kerb_strike(sim, car, strike_speed_m_s);
    const double camber = sim.state(car).wheels[0].camber_offset_rad;
    ASSERT_GT(std::abs(camber), 1.0 * deg);
    EXPECT_EQ(sim.state(car).wheels[0].toe_offset_rad, 0.0);
    sim.set_inputs(car, {.gear = 0});
    to_open_ground(sim, car, 0.0);
    test::run_until(sim, sim.time() + 0.5);
    const double steer = sim.state(car).wheels[0].steer_rad;
    std::printf("camber %.2f°: road-wheel angle %.3f°\n", camber / deg, steer / deg);
    EXPECT_NEAR(steer / (v.damage.camber_thrust_ratio * camber), 1.0, 0.05);
}

// The mean curvature of the car's path, yaw rate / speed, coasting straight ahead in neutral
// with the steering centred from 5 m/s, from 2 s to 6 s, 1/m.
double coasting_curvature(Simulation& sim, VehicleId car) {
    sim.set_inputs(car, {.gear = 0});
    to_open_ground(sim, car, 5.0);
    const double t0 = sim.time();
    double sum = 0.0;
    int n = 0;
    while (sim.time() < t0 + 6.0) {
        sim.step();
        const VehicleState s = sim.state(car);
        if (sim.time() < t0 + 2.0) continue;
        sum += s.angular_velocity.z / s.forward_speed_m_s;
        ++n;
    }
    return sum / n;
}

TEST(Damage, ABentWheelPullsTheCarByTheBicycleModelsCurvature) {
    // One front wheel toed by δ, the other straight: with equal tyres and loads the axle's force
    // is that of both steered by δ/2, and at low speed (a_y well under 0.01 g, where the
    // understeer term is under 1 % of the angle) the path's curvature is δ_f / L.
    VehicleSettings v = corvette_without_damage();
    v.axles.back().differential.type = DifferentialType::open; // a limited-slip preload resists the turn
    v.damage.wheel_bend_impulse_n_s = 100.0;
    v.damage.toe_deg_per_kn_s = 20.0;
    v.damage.max_toe_deg = 1.5;
    Simulation sim(kerb_world(v), every_contact());
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    kerb_strike(sim, car, strike_speed_m_s);
    const double toe = sim.state(car).wheels[0].toe_offset_rad;
    ASSERT_NEAR(toe, 1.5 * deg, 1e-12) << "the bend should reach its cap";
    const double curvature = coasting_curvature(sim, car);
    const double expected = 0.5 * toe / v.wheelbase_m();
    std::printf("bent toe %.2f°: path curvature %.5f 1/m, bicycle model %.5f 1/m\n", toe / deg, curvature, expected);
    EXPECT_NEAR(curvature / expected, 1.0, 0.05);
    // Repaired, it runs straight: under 2 % of the damaged car's curvature.
    sim.repair(car);
    const double repaired = coasting_curvature(sim, car);
    std::printf("repaired: path curvature %.6f 1/m\n", repaired);
    EXPECT_LT(std::abs(repaired), 0.02 * expected);
}

// A car with a flat left front tyre (from a kerb strike) beside an intact one, both coasting in
// neutral on open ground from 15 m/s for 1 s; then fn(flat car's state, intact car's, and each
// after `more` further steps, the flat tyre's mean load over them).
struct Coast {
    VehicleState flat0, intact0, flat1, intact1;
    double flat_load_n = 0.0;
};
Coast coast_with_a_flat(const VehicleSettings& v, int more) {
    Simulation sim(kerb_world(v), every_contact());
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    kerb_strike(sim, car, strike_speed_m_s);
    EXPECT_TRUE(sim.state(car).wheels[0].tyre_flat);
    EXPECT_FALSE(sim.state(car).wheels[1].tyre_flat);
    Simulation ref_sim(test::plane_world());
    const VehicleId ref = ref_sim.add_vehicle(corvette_without_damage(), {{0, 0, 0}, 0.0});
    test::run_until(ref_sim, 0.5);
    sim.set_inputs(car, {.gear = 0});
    ref_sim.set_inputs(ref, {.gear = 0});
    to_open_ground(sim, car, 15.0);
    ref_sim.teleport(ref, {{60.0, 0.0, 0.0}, 0.0}, 15.0);
    for (int i = 0; i < 500; ++i) {
        sim.step();
        ref_sim.step();
    }
    Coast c;
    c.flat0 = sim.state(car);
    c.intact0 = ref_sim.state(ref);
    for (int i = 0; i < more; ++i) {
        sim.step();
        ref_sim.step();
        c.flat_load_n += sim.state(car).wheels[0].normal_load_n / more;
    }
    c.flat1 = sim.state(car);
    c.intact1 = ref_sim.state(ref);
    return c;
}

VehicleSettings with_punctures(double radius_loss_m, double rolling_resistance) {
    VehicleSettings v = corvette_without_damage();
    v.damage.tyre_puncture_impulse_n_s = 100.0;
    v.damage.flat_tyre_grip_scale = 0.5;
    v.damage.flat_tyre_rolling_resistance = rolling_resistance;
    v.damage.flat_tyre_radius_loss_m = radius_loss_m;
    return v;
}

TEST(Damage, AFlatTyreRollsOnTheSmallerRadius) {
    // Free rolling (no added drag): the flat wheel turns faster than its intact partner by
    // R / (R − loss).
    const VehicleSettings v = with_punctures(0.06, 0.0);
    const Coast c = coast_with_a_flat(v, 0);
    const double r = v.front_axle().wheel_radius_m, expected = r / (r - 0.06);
    const double ratio = c.flat0.wheels[0].spin_rad_s / c.flat0.wheels[1].spin_rad_s;
    std::printf("flat/intact spin %.4f, closed form %.4f\n", ratio, expected);
    EXPECT_NEAR(ratio / expected, 1.0, 0.005);
}

TEST(Damage, AFlatTyreDragsByItsRollingResistance) {
    // Over 2 s the flat tyre's added Crr·Fz (at its measured load) slows the car by
    // Crr·Fz·t/m_e more than the intact car, m_e = m + ΣI/R² with the wheels' spin inertia.
    const VehicleSettings v = with_punctures(0.0, 0.12);
    const Coast c = coast_with_a_flat(v, 1000);
    const double extra = (c.flat0.forward_speed_m_s - c.flat1.forward_speed_m_s) -
                         (c.intact0.forward_speed_m_s - c.intact1.forward_speed_m_s);
    double m_e = v.body.curb_mass_kg;
    for (const AxleSettings& a : v.axles)
        m_e += a.wheel_count * a.wheel_inertia_kgm2 / (a.wheel_radius_m * a.wheel_radius_m);
    const double expected = 0.12 * c.flat_load_n / m_e * 2.0;
    std::printf("flat tyre at %.0f N: extra speed lost in 2 s %.4f m/s, closed form %.4f m/s\n", c.flat_load_n, extra,
                expected);
    EXPECT_NEAR(extra / expected, 1.0, 0.05);
}

TEST(Damage, ABrokenSteeringArmLeavesItsWheelStraight) {
    VehicleSettings v = corvette_without_damage();
    v.damage.steering_break_impulse_n_s = 100.0;
    Simulation sim(kerb_world(v), every_contact());
    const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
    kerb_strike(sim, car, strike_speed_m_s);
    ASSERT_TRUE(sim.state(car).wheels[0].steering_broken);
    EXPECT_FALSE(sim.state(car).wheels[1].steering_broken);
    to_open_ground(sim, car, 0.0);
    sim.set_inputs(car, {.steering = 1.0, .gear = 0});
    test::run_until(sim, sim.time() + 1.0);
    const VehicleState s = sim.state(car);
    EXPECT_NEAR(s.wheels[0].steer_rad, 0.0, 2e-3);
    // The right wheel, outside the turn, steers less than the lock by the Ackermann geometry.
    EXPECT_GT(s.wheels[1].steer_rad, 0.6 * v.steering.lock_angle_rad);
    // Repair mends it: the wheel follows the steering again.
    sim.repair(car);
    EXPECT_FALSE(sim.state(car).wheels[0].steering_broken);
    test::run_until(sim, sim.time() + 0.5);
    EXPECT_GT(sim.state(car).wheels[0].steer_rad, 0.8 * v.steering.lock_angle_rad);
}

// A rigid-wall impact at a speed, then 1 s standing.
void barrier(Simulation& sim, VehicleId car, const VehicleSettings& v, double speed_m_s) {
    test::run_until(sim, 0.5);
    sim.teleport(car, {{30.0 - 1.0 - (v.front_axle().position_x_m + v.body.front_overhang_m), 0.0, 0.0}, 0.0},
                 speed_m_s);
    sim.set_inputs(car, {.gear = 0});
    test::run_until(sim, sim.time() + 1.0);
}

// The linear crush model's residual crush after a full-width impact at v0 (test_crush_zones.cpp
// derives it): ½·m·v0² = w·(A·x + B·x²/2) gives the deepest x, less the elastic spring-back.
double residual_closed_form(const VehicleSettings& v, double v0) {
    const CrushZoneSettings& z = v.crush_zones.front();
    const double m = v.body.curb_mass_kg, e = 0.5 * m * v0 * v0;
    const double a = 0.5 * z.width_m * z.b_n_per_m2, b = z.width_m * z.a_n_per_m;
    const double x = (-b + std::sqrt(b * b + 4.0 * a * e)) / (2.0 * a);
    return x - (z.a_n_per_m + z.b_n_per_m2 * x) / z.rebound_b_n_per_m2;
}

TEST(Damage, AFrontCrushSendsTheEngineIntoLimpModeThenSeizesIt) {
    VehicleSettings v = corvette_without_damage();
    ASSERT_EQ(v.crush_zones.front().side, CrushSide::front);
    v.damage.engine_limp_crush_m = 0.10;
    v.damage.engine_limp_throttle = 0.3;
    v.damage.engine_seize_crush_m = 0.30;
    const double slow = 20.0 / 3.6, fast = 56.0 / 3.6;
    // The model's residuals bracket the thresholds as the test means them to.
    ASSERT_GT(residual_closed_form(v, slow), 0.10);
    ASSERT_LT(residual_closed_form(v, slow), 0.30);
    ASSERT_GT(residual_closed_form(v, fast), 0.30);

    {
        Simulation sim(test::wall_world(30.0, 2.0));
        const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
        barrier(sim, car, v, slow);
        const VehicleState s = sim.state(car);
        std::printf("20 km/h: residual crush %.3f m (closed form %.3f)\n", s.crush[0].residual_m,
                    residual_closed_form(v, slow));
        EXPECT_TRUE(s.engine_limp);
        EXPECT_FALSE(s.engine_seized);
        EXPECT_TRUE(s.engine_running);
        // In limp mode full throttle is the cap: the car pulls away as an intact one at 0.3 throttle.
        VehicleSettings intact = v;
        intact.damage = DamageSettings{};
        Simulation ref_sim(test::wall_world(30.0, 2.0));
        const VehicleId ref = ref_sim.add_vehicle(intact, {{0, 0, 0}, 0.0});
        test::run_until(ref_sim, sim.time());
        to_open_ground(sim, car, 0.0);
        ref_sim.teleport(ref, {{60.0, 0.0, 0.0}, 0.0}, 0.0);
        sim.set_inputs(car, {.throttle = 1.0, .gear = 1, .automatic = true});
        ref_sim.set_inputs(ref, {.throttle = 0.3, .gear = 1, .automatic = true});
        for (int i = 0; i < 1500; ++i) {
            sim.step();
            ref_sim.step();
        }
        EXPECT_GT(ref_sim.state(ref).forward_speed_m_s, 2.0);
        EXPECT_NEAR(sim.state(car).forward_speed_m_s, ref_sim.state(ref).forward_speed_m_s, 1e-9);
    }
    {
        Simulation sim(test::wall_world(30.0, 2.0));
        const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
        barrier(sim, car, v, fast);
        EXPECT_TRUE(sim.state(car).engine_seized);
        EXPECT_FALSE(sim.state(car).engine_running);
        // The starter cannot turn a seized engine, declutched or not.
        sim.set_inputs(car, {.clutch = 1.0, .gear = 0, .starter = true});
        test::run_until(sim, sim.time() + 1.0);
        EXPECT_FALSE(sim.state(car).engine_running);
        // A repaired car starts.
        sim.repair(car);
        EXPECT_FALSE(sim.state(car).engine_seized);
        EXPECT_FALSE(sim.state(car).engine_limp);
        test::run_until(sim, sim.time() + 1.0);
        EXPECT_TRUE(sim.state(car).engine_running);
    }
}

TEST(Damage, ATeleportKeepsTheDamageAndACarWithoutADamageTableTakesNone) {
    VehicleSettings v = corvette_without_damage();
    v.damage.tyre_puncture_impulse_n_s = 100.0;
    v.damage.flat_tyre_grip_scale = 0.5;
    v.damage.flat_tyre_radius_loss_m = 0.05;
    {
        Simulation sim(kerb_world(v), every_contact());
        const VehicleId car = sim.add_vehicle(v, {{0, 0, 0}, 0.0});
        kerb_strike(sim, car, strike_speed_m_s);
        ASSERT_TRUE(sim.state(car).wheels[0].tyre_flat);
        to_open_ground(sim, car, 3.0);
        EXPECT_TRUE(sim.state(car).wheels[0].tyre_flat);
        sim.reset(car);
        EXPECT_TRUE(sim.state(car).wheels[0].tyre_flat);
    }
    {
        const VehicleSettings plain = corvette_without_damage();
        Simulation sim(kerb_world(plain), every_contact());
        const VehicleId car = sim.add_vehicle(plain, {{0, 0, 0}, 0.0});
        const Strike s = kerb_strike(sim, car, strike_speed_m_s);
        ASSERT_FALSE(s.peaks_n_s.empty());
        const VehicleState st = sim.state(car);
        for (const WheelState& w : st.wheels) {
            EXPECT_EQ(w.toe_offset_rad, 0.0);
            EXPECT_EQ(w.camber_offset_rad, 0.0);
            EXPECT_FALSE(w.tyre_flat);
            EXPECT_FALSE(w.steering_broken);
        }
        EXPECT_FALSE(st.engine_limp);
    }
}

// The shipped F3 file (it has no [damage]) with one appended.
void expect_file_error(const std::string& table, const std::string& key, const std::string& part) {
    const test::TempDir dir;
    std::ifstream in(test::repo_path("vehicles/dallara_f3.toml"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    test::expect_vehicle_file_error(dir.write("f3_damage.toml", text + "\n[damage]\n" + table), key, part);
}

TEST(Damage, BadDamageTablesNameTheFileLineAndKey) {
    expect_file_error("wheel_bend_impulse = 400\n", "damage.wheel_bend_impulse", "unknown");
    expect_file_error("max_toe_deg = 60\n", "damage.max_toe_deg", "toe angle");
    expect_file_error("tyre_puncture_impulse_n_s = \"hard\"\n", "damage.tyre_puncture_impulse_n_s", "expected a number");
    expect_file_error("wheel_bend_impulse_n_s = 400\n", "damage.wheel_bend_impulse_n_s", "toe_deg_per_kn_s");
    expect_file_error("toe_deg_per_kn_s = 1.0\n", "damage.max_toe_deg", "cap");
    expect_file_error("engine_limp_crush_m = 0.3\nengine_seize_crush_m = 0.2\n", "damage.engine_seize_crush_m",
                      "limp");
    // In code, validate_vehicle checks the same ranges.
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.damage.flat_tyre_grip_scale = 2.0;
    EXPECT_THROW(validate_vehicle(v), FileError);
}

} // namespace
} // namespace vde
