// Surface types under the wheels (core/surface_lookup, both car models): which surface is where,
// and the grip they give. Braking distances and skidpad limits on dry asphalt, gravel and ice
// patches against closed forms written here from the files' numbers (docs/world-format.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "core/height_grid.hpp"
#include "core/surface_lookup.hpp"
#include "maneuvers/cruise.hpp"
#include "maneuvers/path.hpp"
#include "maneuvers/path_driver.hpp"
#include "maneuvers/speed_driver.hpp"
#include "maneuvers/test_car.hpp"
#include "support/fixtures.hpp"
#include "support/temp_dir.hpp"

#include <toml++/toml.h>
#include <unistd.h>

using namespace vde;

// Debian's libstb (which libvde links) carries stb_image_write; declared here as the header's
// implementation section would declare it.
extern "C" int stbi_write_png(char const* filename, int w, int h, int comp, const void* data, int stride_in_bytes);

namespace {

const std::string standard = test::repo_path("worlds/surfaces/standard.toml");

// A level plane of dry asphalt (friction_scale 1) with the standard surfaces and one rectangular
// patch of `surface` over x0..x1, y0..y1.
WorldSettings patch_world(const std::string& surface, double x0, double x1, double y0, double y1) {
    test::TempDir dir;
    auto n = [](double v) { return std::to_string(v); };
    const std::string text =
        "name = \"Patch\"\nsurfaces_file = \"" + standard +
        "\"\n[terrain]\nkind = \"plane\"\nbase_height_m = 0\nslope_grade = 0\n"
        "[[surface_polygons]]\nsurface = \"" + surface + "\"\npoints = [[" + n(x0) + ", " + n(y0) + "], [" + n(x1) + ", " +
        n(y0) + "], [" + n(x1) + ", " + n(y1) + "], [" + n(x0) + ", " + n(y1) + "]]\n"
        "[environment]\ngravity_m_s2 = 9.81\nair_density_kg_m3 = 1.225\nfriction_scale = 1.0\nbody_friction = 0.5\n";
    return load_world(dir.write("patch.toml", text));
}

double grip_of(const WorldSettings& w, const std::string& name) {
    for (const SurfaceType& s : w.surfaces)
        if (s.name == name) return s.grip_scale;
    ADD_FAILURE() << "no surface " << name;
    return 0.0;
}

// The Corvette without ABS, without tyre load sensitivity and with an open differential, so that
// a locked wheel slides at exactly sliding_friction × grip × load, the closed forms need no weight
// transfer, and no yaw moment that does not scale with grip acts on the car (a limited-slip
// differential's preload pushes the car wide by the same moment on ice as on asphalt: with the
// file's, the skidpad limit on ice comes out 18 % under grip × the asphalt one).
VehicleSettings test_corvette() {
    VehicleSettings v = test::shipped_vehicle("corvette_c5");
    v.aids.abs = false;
    v.aids.traction_control = false;
    for (AxleSettings& a : v.axles) {
        a.tyre.load_sensitivity = 0.0;
        a.downforce_area_m2 = 0.0;
        a.differential = DifferentialSettings{};
    }
    return v;
}

const char* name_of(Model m) { return m == Model::ode ? "ode" : "analytic"; }

using Case = std::tuple<const char*, Model>;
std::string case_name(const ::testing::TestParamInfo<Case>& i) {
    return std::string(std::get<0>(i.param)) + "_" + name_of(std::get<1>(i.param));
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Which surface is where (no ODE)

TEST(SurfaceLookup, AWorldWithoutSurfacesIsFrictionScaleEverywhere) {
    WorldSettings w = test::plane_world();
    w.friction_scale = 0.7;
    const core::SurfaceLookup look(w);
    EXPECT_TRUE(look.uniform());
    EXPECT_EQ(look.surface_at(12.0, -40.0), -1);
    EXPECT_EQ(look.grip_scale(-1), 0.7); // bit for bit the world's scale
    EXPECT_EQ(look.rolling_resistance(-1), 0.0);
    EXPECT_EQ(look.surface_class(-1), SurfaceClass::asphalt);
}

TEST(SurfaceLookup, PolygonsOverRoadsOverTheMapOverTheBase) {
    test::TempDir dir;
    // A 4 x 2 grey map over 40 x 20 m at (100, 0): west half black, east half white.
    std::vector<std::uint16_t> px(8);
    for (int k = 0; k < 8; ++k) px[static_cast<std::size_t>(k)] = (k % 4) < 2 ? 0 : 255;
    core::write_grey_png(dir.file("map.png"), 4, 2, 8, px);
    WorldSettings w = test::plane_world();
    w.surfaces = {{"dry", 1.0, 0.0, SurfaceClass::asphalt}, {"ice", 0.12, 0.0, SurfaceClass::ice},
                  {"grass", 0.5, 0.07, SurfaceClass::grass}, {"gravel", 0.7, 0.01, SurfaceClass::gravel}};
    w.base_surface = 2;
    w.friction_scale = 0.5;
    w.surface_map.image = dir.file("map.png");
    w.surface_map.width_px = 4;
    w.surface_map.height_px = 2;
    w.surface_map.centre_x_m = 100.0;
    w.surface_map.size_x_m = 40.0;
    w.surface_map.size_y_m = 20.0;
    w.surface_map.colours = {{0, 0, 0, 1}, {255, 255, 255, 0}};
    Road r;
    r.name = "r";
    r.x_m = {90.0, 90.0};
    r.y_m = {-50.0, 50.0};
    r.width_m = 4.0;
    r.surface = 3;
    w.roads.push_back(r);
    SurfacePolygon p;
    p.x_m = {85.0, 95.0, 95.0};
    p.y_m = {5.0, 5.0, 9.0};
    p.surface = 1;
    w.surface_polygons.push_back(p);
    validate_world(w);
    const core::SurfaceLookup look(w);
    EXPECT_EQ(look.surface_at(0.0, 0.0), 2);     // the base
    EXPECT_EQ(look.surface_at(85.0, -5.0), 1);   // the map's black (west) half
    EXPECT_EQ(look.surface_at(115.0, 9.0), 0);   // its white (east) half, in the top row
    EXPECT_EQ(look.surface_at(120.5, 0.0), 2);   // beyond its east edge
    EXPECT_EQ(look.surface_at(90.0, -30.0), 3);  // the road, off the map
    EXPECT_EQ(look.surface_at(91.5, -5.0), 3);   // the road over the map
    EXPECT_EQ(look.surface_at(92.5, -5.0), 1);   // just off the road: the map
    EXPECT_EQ(look.surface_at(94.0, 6.0), 1);    // the polygon over the road
    EXPECT_EQ(look.surface_at(90.0, 8.0), 3);    // outside the triangle, on the road
    EXPECT_EQ(look.grip_scale(3), 0.7);
    EXPECT_EQ(look.rolling_resistance(2), 0.07);
    EXPECT_EQ(look.grip_scale(-1), 0.5);         // -1 is the base surface, here grass
    EXPECT_EQ(look.surface_class(-1), SurfaceClass::grass);
    EXPECT_EQ(look.surface_at(std::nan(""), 0.0), 2);
}

TEST(SurfaceLookup, AnRgbMapFromAWorldFile) {
    // A 3 x 2 RGB map painted in the colours of a track: grey asphalt, green grass, brown mud.
    test::TempDir dir;
    const unsigned char rgb[] = {128, 128, 128, 0, 160, 0, 120, 80, 40,   // top row (north)
                                 0,   160, 0,   128, 128, 128, 128, 128, 128};
    ASSERT_NE(stbi_write_png(dir.file("track.png").c_str(), 3, 2, 3, rgb, 9), 0);
    const std::string text =
        "name = \"RGB\"\nsurfaces_file = \"" + standard +
        "\"\n[terrain]\nkind = \"plane\"\nbase_height_m = 0\nslope_grade = 0\n"
        "[surface_map]\nimage = \"track.png\"\nwidth_px = 3\nheight_px = 2\ncentre_x_m = 0\ncentre_y_m = 0\n"
        "size_x_m = 30\nsize_y_m = 20\n"
        "[[surface_map.colours]]\ncolour = [128, 128, 128]\nsurface = \"dry_asphalt\"\n"
        "[[surface_map.colours]]\ncolour = [0, 160, 0]\nsurface = \"grass\"\n"
        "[[surface_map.colours]]\ncolour = [120, 80, 40]\nsurface = \"mud\"\n"
        "[environment]\ngravity_m_s2 = 9.81\nair_density_kg_m3 = 1.225\nfriction_scale = 1.0\nbody_friction = 0.5\n";
    const WorldSettings w = load_world(dir.write("rgb.toml", text));
    const core::SurfaceLookup look(w);
    auto name = [&](double x, double y) { return w.surfaces[static_cast<std::size_t>(look.surface_at(x, y))].name; };
    // Cells are 10 m square; the top row spans y 0..10, the bottom row -10..0.
    EXPECT_EQ(name(-10.0, 5.0), "dry_asphalt");
    EXPECT_EQ(name(0.0, 5.0), "grass");
    EXPECT_EQ(name(10.0, 5.0), "mud");
    EXPECT_EQ(name(-10.0, -5.0), "grass");
    EXPECT_EQ(name(10.0, -5.0), "dry_asphalt");
    EXPECT_EQ(look.surface_at(20.0, 0.0), -1); // off the map: the default base
    EXPECT_EQ(look.surface_class(look.surface_at(10.0, 5.0)), SurfaceClass::mud);
}

TEST(SurfaceLookup, TheStandardFileCarriesEveryClass) {
    const WorldSettings w = patch_world("ice", 0, 1, 0, 1);
    ASSERT_EQ(w.surfaces.size(), 9u);
    std::vector<std::string> names;
    for (const SurfaceType& s : w.surfaces) names.push_back(s.name);
    EXPECT_EQ(names, (std::vector<std::string>{"dry_asphalt", "wet_asphalt", "concrete", "gravel", "grass", "sand",
                                               "mud", "snow", "ice"}));
    for (int c = 0; c <= static_cast<int>(SurfaceClass::ice); ++c)
        EXPECT_TRUE(std::any_of(w.surfaces.begin(), w.surfaces.end(),
                                [&](const SurfaceType& s) { return static_cast<int>(s.surface_class) == c; }));
}

// ---------------------------------------------------------------------------------------------
// Grip on each surface, both car models

class SurfaceGrip : public ::testing::TestWithParam<Case> {};

TEST_P(SurfaceGrip, LockedWheelBrakingDistanceScalesWithGrip) {
    // From 20 m/s, every wheel locked on a patch that covers the whole stop. A locked tyre slides
    // at mu = sliding_friction × grip_scale, and drag ½ρCdA v² adds, so the deceleration is
    // a(v) = a0 + k v² with a0 = mu g and k = ½ρCdA / m, whose stopping distance is
    // d = ln(1 + k v0² / a0) / (2k). (The surface's rolling resistance acts on rolling wheels
    // only, and these are locked.)
    const auto [surface, model] = GetParam();
    const WorldSettings w = patch_world(surface, -20.0, 1000.0, -30.0, 30.0);
    const VehicleSettings v = test_corvette();
    const double s = grip_of(w, surface);
    ASSERT_EQ(v.front_axle().tyre.sliding_friction, v.rear_axle().tyre.sliding_friction);
    const double mu = v.front_axle().tyre.sliding_friction * s;
    const double v0 = 20.0, g = w.gravity_m_s2;
    const double k = 0.5 * w.air_density_kg_m3 * v.aero.drag_coefficient * v.aero.frontal_area_m2 / v.body.curb_mass_kg;
    const double closed = std::log(1.0 + k * v0 * v0 / (mu * g)) / (2.0 * k);

    SimulationConfig cfg;
    cfg.model = model;
    Simulation sim(w, cfg);
    const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    sim.set_velocity(id, v0);
    sim.set_inputs(id, {.brake = 1.0, .gear = 0});
    while (sim.state(id).forward_speed_m_s > 0.05 && sim.time() < 60.0) sim.step();
    const double d = sim.state(id).distance_m;
    for (const WheelState& ws : sim.state(id).wheels) EXPECT_EQ(w.surfaces[ws.surface].name, surface);
    std::printf("[measured] %s (%s): stop from 20 m/s in %.2f m, closed form %.2f m (grip %.2f), %+.2f %%\n", surface,
                name_of(model), d, closed, s, 100.0 * (d / closed - 1.0));
    EXPECT_NEAR(d, closed, 0.05 * closed);
}

TEST_P(SurfaceGrip, SkidpadLimitScalesWithGrip) {
    // A 45.72 m radius circle (the skidpad maneuver's) on a patch, the target v²/R ramped from
    // 0.3 of the closed-form limit as slowly as the maneuver ramps on asphalt, scaled by the
    // grip. With no load sensitivity and no downforce, both axles saturate together at
    // a_y = lateral_peak_friction × grip_scale × g; the best 2 s average held within 1 m of the
    // line is the measured limit.
    const auto [surface, model] = GetParam();
    const double radius = 45.72;
    ManeuverOptions o;
    o.model = model;
    o.world = patch_world(surface, -80.0, 80.0, -40.0, 2.0 * radius + 40.0);
    VehicleSettings v = test_corvette();
    v.aids.traction_control = true; // the speed driver's throttle must not spin the rear tyres on ice
    const double s = grip_of(*o.world, surface);
    ASSERT_EQ(v.front_axle().tyre.lateral_peak_friction, v.rear_axle().tyre.lateral_peak_friction);
    const double closed = v.front_axle().tyre.lateral_peak_friction * s * o.world->gravity_m_s2;

    const double start = 0.3 * closed, ramp = 0.1 * closed / 9.81; // m/s², m/s³
    const double v0 = std::sqrt(start * radius);
    maneuvers::TestCar car(v, o, 0.0, 0.0, 0.0, v0, maneuvers::cruise_gear(v, v0));
    const maneuvers::Path circle =
        maneuvers::Path::circle({0.0, radius}, radius, -0.5 * std::numbers::pi, 40, 0.25);
    maneuvers::PathDriver steering(circle, v);
    maneuvers::SpeedDriver speed;
    speed.preset(0.2);
    struct Sample {
        double t, ay, offset;
    };
    std::deque<Sample> window;
    double best = 0.0;
    DriverInputs in;
    in.automatic = true;
    in.gear = 1;
    while (car.time() < 8.0 + 1.2 * 0.7 * closed / ramp) {
        const double t = car.time();
        const double target = start + ramp * std::max(0.0, t - 8.0);
        const maneuvers::Pedals p = speed.update(std::sqrt(target * radius), car.speed(), car.dt());
        in.throttle = p.throttle;
        in.brake = p.brake;
        in.steering = steering.steer(car);
        car.set_inputs(in);
        car.step();
        const maneuvers::Vec2 cg = car.cg();
        const double r = std::hypot(cg.x, cg.y - radius);
        const double vh = std::hypot(car.state().velocity.x, car.state().velocity.y);
        if (std::abs(r - radius) > 3.0 && t > 8.0) break;
        if (t < 8.0) continue;
        window.push_back({car.time(), vh * vh / r, r - radius});
        while (window.front().t < car.time() - 2.0) window.pop_front();
        if (window.back().t - window.front().t < 2.0 - 2.0 * car.dt()) continue;
        bool held = true;
        double sum = 0.0;
        for (const Sample& q : window) {
            held = held && std::abs(q.offset) <= 1.0;
            sum += q.ay;
        }
        if (held) best = std::max(best, sum / static_cast<double>(window.size()));
    }
    std::printf("[measured] %s (%s): skidpad limit %.3f m/s2, closed form %.3f m/s2 (grip %.2f), %+.2f %%\n", surface,
                name_of(model), best, closed, s, 100.0 * (best / closed - 1.0));
    EXPECT_NEAR(best, closed, 0.05 * closed);
}

INSTANTIATE_TEST_SUITE_P(DryGravelIce, SurfaceGrip,
                         ::testing::Combine(::testing::Values("dry_asphalt", "gravel", "ice"),
                                            ::testing::Values(Model::ode, Model::analytic)),
                         case_name);

TEST(SurfaceRollingResistance, CoastingOnSandLosesTheSurfacesShare) {
    // Coasting in neutral at 10 m/s, the car slows by drag, the tyre's Crr(v) and the surface's
    // extra coefficient: a = g (Crr(v) + rr_surface) + ½ρCdA v² / m (wheel inertia adds
    // Σ I / r² to the mass being slowed). On sand (0.14 extra) against dry asphalt (0).
    const VehicleSettings v = test_corvette();
    for (const char* surface : {"dry_asphalt", "sand"}) {
        const WorldSettings w = patch_world(surface, -20.0, 1000.0, -30.0, 30.0);
        double rr = 0.0;
        for (const SurfaceType& t : w.surfaces)
            if (t.name == surface) rr = t.rolling_resistance;
        Simulation sim(w);
        const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
        sim.set_velocity(id, 10.0);
        sim.set_inputs(id, {.gear = 0});
        test::run_until(sim, 0.5);
        const double u0 = sim.state(id).forward_speed_m_s;
        test::run_until(sim, 1.5);
        const double u1 = sim.state(id).forward_speed_m_s;
        const double um = 0.5 * (u0 + u1);
        const TyreSettings& t = v.front_axle().tyre;
        const double crr = t.rolling_resistance * (1.0 + um / t.rolling_resistance_doubling_speed_m_s);
        double inertia = 0.0;
        for (const AxleSettings& a : v.axles)
            inertia += a.wheel_count * a.wheel_inertia_kgm2 / (a.wheel_radius_m * a.wheel_radius_m);
        const double m = v.body.curb_mass_kg;
        const double closed = (m * w.gravity_m_s2 * (crr + rr) +
                               0.5 * w.air_density_kg_m3 * v.aero.drag_coefficient * v.aero.frontal_area_m2 * um * um) /
                              (m + inertia);
        const double measured = u0 - u1; // over 1 s
        std::printf("[measured] coasting at %.1f m/s on %s: %.4f m/s2, closed form %.4f m/s2\n", um, surface, measured,
                    closed);
        EXPECT_NEAR(measured, closed, 0.05 * closed);
    }
}

TEST(SurfaceState, EachWheelReportsTheSurfaceUnderIt) {
    // The left wheels on an ice strip (y > 0), the right ones on the base asphalt.
    for (Model model : {Model::ode, Model::analytic}) {
        const WorldSettings w = patch_world("ice", -50.0, 50.0, 0.0, 10.0);
        SimulationConfig cfg;
        cfg.model = model;
        Simulation sim(w, cfg);
        const VehicleId id = sim.add_vehicle(test::shipped_vehicle("corvette_c5"), {{0, 0, 0}, 0});
        test::run_until(sim, 0.1);
        const VehicleState st = sim.state(id);
        ASSERT_EQ(st.wheels.size(), 4u);
        EXPECT_EQ(w.surfaces[st.wheels[front_left].surface].name, "ice") << name_of(model);
        EXPECT_EQ(st.wheels[front_left].surface_class, SurfaceClass::ice);
        EXPECT_EQ(st.wheels[rear_left].surface_class, SurfaceClass::ice);
        EXPECT_EQ(st.wheels[front_right].surface, -1) << name_of(model);
        EXPECT_EQ(st.wheels[rear_right].surface_class, SurfaceClass::asphalt);
    }
}

TEST(SurfaceDeterminism, ABaseSurfaceOfGripOneIsTheWorldWithoutSurfaces) {
    // Naming dry asphalt (grip 1, no rolling resistance) as the base changes nothing, bit for bit.
    WorldSettings plain = test::plane_world();
    WorldSettings named = plain;
    named.surfaces = {{"dry_asphalt", 1.0, 0.0, SurfaceClass::asphalt}};
    named.base_surface = 0;
    auto run = [](const WorldSettings& w) {
        Simulation sim(w);
        const VehicleId id = sim.add_vehicle(test::shipped_vehicle("audi_tt"), {{0, 0, 0}, 0});
        sim.set_inputs(id, {.throttle = 0.6, .steering = 0.3, .gear = 1});
        test::run_until(sim, 3.0);
        return sim.state(id);
    };
    const VehicleState a = run(plain), b = run(named);
    EXPECT_EQ(a.position.x, b.position.x);
    EXPECT_EQ(a.position.y, b.position.y);
    EXPECT_EQ(a.velocity.x, b.velocity.x);
    EXPECT_EQ(a.wheels[rear_left].spin_rad_s, b.wheels[rear_left].spin_rad_s);
}

TEST(SurfaceGripMagicFormula, LockedWheelsSlideAtTheFormulasSlidingFrictionTimesGrip) {
    // The Corvette on the shipped Magic Formula tyre (tests/test_vehicle_tyre_model.cpp does the
    // same on asphalt), braked to lock on an ice patch: the deceleration is
    // grip × D sin(C atan(B − E (B − atan B))) × g, B = Kx / (C D), from the coefficient file.
    namespace fs = std::filesystem;
    const fs::path vehicles = fs::path(VDE_SOURCE_DIR) / "vehicles";
    std::ifstream in(vehicles / "corvette_c5.toml");
    std::string text, line;
    bool skipping = false;
    while (std::getline(in, line)) {
        if (line == "[axles.tyre]") {
            text += "[axles.tyre]\nmodel = \"magic_formula\"\nmagic_formula_file = \"tyres/tno_205_60r15_example.toml\"\n"
                    "rolling_resistance = 0.010\nrolling_resistance_doubling_speed_m_s = 44.4\n";
            skipping = true;
            continue;
        }
        if (skipping && !line.empty() && line[0] == '[') skipping = false;
        if (!skipping) text += line + "\n";
    }
    const fs::path path = vehicles / ("test_surface_mf_" + std::to_string(::getpid()) + ".toml.tmp");
    std::ofstream(path) << text;
    VehicleSettings v = load_vehicle(path.string());
    fs::remove(path);
    v.aids.abs = false;
    const toml::table mf = toml::parse_file((vehicles / "tyres/tno_205_60r15_example.toml").string());
    auto c = [&](const char* k) { return mf["magic_formula"][k].value<double>().value(); };
    const double C = c("pcx1"), D = c("pdx1"), E = c("pex1");
    const double B = c("pkx1") / (C * D);
    const double slide = D * std::sin(C * std::atan(B - E * (B - std::atan(B))));
    const WorldSettings w = patch_world("ice", -20.0, 1000.0, -30.0, 30.0);
    const double closed = grip_of(w, "ice") * slide * w.gravity_m_s2;
    for (Model model : {Model::ode, Model::analytic}) {
        SimulationConfig cfg;
        cfg.model = model;
        Simulation sim(w, cfg);
        const VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
        sim.set_velocity(id, 15.0);
        sim.set_inputs(id, {.brake = 1.0, .gear = 0});
        test::run_until(sim, 0.5); // to lock and settle
        const double v0 = sim.state(id).forward_speed_m_s;
        test::run_until(sim, 2.5); // 2 s of sliding
        const double v1 = sim.state(id).forward_speed_m_s, vm = 0.5 * (v0 + v1);
        const double decel = (v0 - v1) / 2.0;
        // Plus the drag at the mean speed, ½ρCdA v² / m.
        const double expected = closed + 0.5 * w.air_density_kg_m3 * v.aero.drag_coefficient * v.aero.frontal_area_m2 *
                                             vm * vm / v.body.curb_mass_kg;
        std::printf("[measured] Magic Formula tyre locked on ice (%s): %.4f m/s2, closed form %.4f m/s2\n", name_of(model),
                    decel, expected);
        // As on asphalt, the loads move from the formula's nominal one (pdx2): the 5 % band covers it.
        EXPECT_NEAR(decel, expected, 0.05 * expected) << name_of(model);
    }
}

TEST(SurfaceLookup, AnObjectsSurfaceIndexGivesItsGrip) {
    // What the ODE world asks for a ramp's top (WorldObject::surface): any index, -1 the base.
    const WorldSettings w = patch_world("ice", 0, 1, 0, 1);
    const core::SurfaceLookup look(w);
    for (int k = 0; k < static_cast<int>(w.surfaces.size()); ++k) {
        EXPECT_EQ(look.grip_scale(k), w.surfaces[static_cast<std::size_t>(k)].grip_scale);
        EXPECT_EQ(look.rolling_resistance(k), w.surfaces[static_cast<std::size_t>(k)].rolling_resistance);
        EXPECT_EQ(look.surface_class(k), w.surfaces[static_cast<std::size_t>(k)].surface_class);
    }
    EXPECT_EQ(look.grip_scale(-1), w.friction_scale);
}
