// Choosing every vehicle in vde-drive (issue 10): V steps through every file in vehicles/ (the
// three cars, the kart, the truck, the bus empty and laden, the F3, the cartoon car), Shift+V
// back; each new car stands where the last one was, on its wheels, with its own meshes. The app
// runs on a private Xvfb (Mesa llvmpipe).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "car_meshes.hpp"
#include "car_pose.hpp"
#include "car_renderable.hpp"
#include "drive_app.hpp"
#include "support/key_events.hpp"
#include "support/xvfb.hpp"
#include "vde/files.hpp"
#include "vde/telemetry.hpp"
#include "vehicle_catalogue.hpp"

using namespace drive;

namespace {
const std::string vehicles_dir = VDE_SOURCE_DIR "/vehicles";

double up_z(const vde::Quat& q) { return 1.0 - 2.0 * (q.x * q.x + q.y * q.y); }
} // namespace

TEST(DemoVehicles, TheCatalogueHoldsEveryShippedVehicleAndNoTrailer) {
    const std::vector<std::string> list = vehicle_catalogue(vehicles_dir + "/corvette_c5.toml");
    std::vector<std::string> names;
    for (const std::string& f : list) names.push_back(std::filesystem::path(f).filename().string());
    for (const char* shipped : {"audi_tt.toml", "cartoon.toml", "corvette_c5.toml", "dallara_f3.toml", "kart.toml",
                                "mercedes_arocs_6x4.toml", "mercedes_citaro_empty.toml", "mercedes_citaro_laden.toml",
                                "mini_cooper.toml"})
        EXPECT_NE(std::find(names.begin(), names.end(), shipped), names.end()) << shipped;
    for (const std::string& f : list) EXPECT_TRUE(drivable(vde::load_vehicle(f))) << f;
    // A trailer (no engine, no driven axle) is not a car to drive.
    vde::VehicleSettings trailer = vde::load_vehicle(vehicles_dir + "/corvette_c5.toml");
    for (vde::AxleSettings& a : trailer.axles) a.driven = false;
    EXPECT_FALSE(drivable(trailer));
    trailer = vde::load_vehicle(vehicles_dir + "/corvette_c5.toml");
    trailer.engine.torque_curve.clear();
    EXPECT_FALSE(drivable(trailer));
    EXPECT_EQ(catalogue_index(list, vehicles_dir + "/kart.toml"),
              static_cast<std::size_t>(std::find(names.begin(), names.end(), "kart.toml") - names.begin()));
}

namespace {

class DemoVehicleKeys : public ::testing::Test {
protected:
    void SetUp() override {
        xvfb_ = std::make_unique<demo_test::Xvfb>();
        Options o;
        o.vehicle = vehicles_dir + "/corvette_c5.toml";
        o.world = VDE_SOURCE_DIR "/worlds/plane.toml";
        o.width = 320;
        o.height = 180;
        o.screenshot = "unused.png"; // headless: no devices
        vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
        const CarMeshes meshes = load_car_meshes(car);
        app_ = std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
    }
    void TearDown() override {
        app_.reset();
        xvfb_.reset();
    }
    void key(SDL_Scancode sc, bool down, Uint16 mod = 0) { demo_test::send_key(*app_, sc, down, mod); }
    void tap(SDL_Scancode sc, Uint16 mod = 0) {
        key(sc, true, mod);
        key(sc, false, mod);
    }
    void frames(int n) {
        for (int i = 0; i < n; ++i) app_->advance(1.0 / 60.0);
    }
    vde::Vec3 origin() const { return vehicle_origin(app_->session().vehicle(), app_->session().current().state); }
    double yaw() const { return vde::euler_angles(app_->session().current().state.orientation).yaw_rad; }
    std::unique_ptr<demo_test::Xvfb> xvfb_;
    std::unique_ptr<DriveApp> app_;
};

} // namespace

TEST_F(DemoVehicleKeys, VStepsThroughEveryVehicleEachOnItsWheelsWhereTheLastStoodWithItsOwnMeshes) {
    // Drive off and turn a little first, so "where it stood" is not the start.
    key(SDL_SCANCODE_W, true);
    key(SDL_SCANCODE_A, true);
    frames(90);
    key(SDL_SCANCODE_W, false);
    key(SDL_SCANCODE_A, false);
    const std::vector<std::string>& list = app_->catalogue();
    ASSERT_GE(list.size(), 9u);
    const std::size_t start = catalogue_index(list, app_->vehicle_file());
    for (std::size_t k = 1; k <= list.size(); ++k) {
        const vde::Vec3 was = origin();
        const double was_yaw = yaw();
        tap(SDL_SCANCODE_V);
        const std::string& file = list[(start + k) % list.size()];
        const vde::VehicleSettings expected = vde::load_vehicle(file);
        ASSERT_EQ(app_->vehicle_file(), file) << app_->message();
        EXPECT_EQ(app_->session().vehicle().name, expected.name);
        EXPECT_EQ(app_->message().rfind("now driving " + expected.name, 0), 0u) << app_->message();
        // Its own meshes: the body its file names, one wheel mesh per axle.
        const CarMeshes meshes = load_car_meshes(expected);
        EXPECT_EQ(app_->car_graphics().intact_body().vertices.size(), meshes.body.vertices.size()) << file;
        EXPECT_EQ(app_->car_graphics().intact_body().max.x, meshes.body.max.x) << file;
        EXPECT_EQ(app_->car_graphics().wheel_mesh_count(), expected.axles.size()) << file;
        // Where the last one stood, facing the same way, at rest.
        EXPECT_NEAR(origin().x, was.x, 0.3) << file;
        EXPECT_NEAR(origin().y, was.y, 0.3) << file;
        EXPECT_NEAR(std::remainder(yaw() - was_yaw, 2.0 * std::numbers::pi), 0.0, 0.02) << file;
        EXPECT_NEAR(app_->session().current().state.forward_speed_m_s, 0.0, 0.05) << file;
        // And it stands on its wheels: a second later, upright, every wheel down, still there.
        frames(60);
        const vde::VehicleState& s = app_->session().current().state;
        EXPECT_GT(up_z(s.orientation), 0.99) << file;
        for (const vde::WheelState& w : s.wheels) EXPECT_TRUE(w.in_contact) << file;
        EXPECT_NEAR(origin().x, was.x, 0.5) << file;
        EXPECT_NEAR(origin().y, was.y, 0.5) << file;
    }
    EXPECT_EQ(catalogue_index(list, app_->vehicle_file()), start); // round to the Corvette again
    tap(SDL_SCANCODE_V, KMOD_LSHIFT);
    EXPECT_EQ(app_->vehicle_file(), list[(start + list.size() - 1) % list.size()]);
    tap(SDL_SCANCODE_V);
    EXPECT_EQ(app_->vehicle_file(), list[start]);
}
