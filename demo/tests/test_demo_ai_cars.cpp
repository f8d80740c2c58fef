// AI cars in vde-drive (issue 12): --ai-cars N puts N cars on the world's road, each driven by its
// own vde::PathFollower every physics step and drawn with its own meshes; N and Shift+N add and
// remove one; F moves the camera to the next car and the HUD names the car it shows. On the
// default world (worlds/countryside.toml, its road loop), on a private Xvfb (Mesa llvmpipe).
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "car_meshes.hpp"
#include "car_pose.hpp"
#include "car_renderable.hpp"
#include "drive_app.hpp"
#include "frame_report.hpp"
#include "render_target.hpp"
#include "sound_listener.hpp"
#include "support/image.hpp"
#include "support/key_events.hpp"
#include "support/run.hpp"
#include "support/xvfb.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"
#include "vehicle_catalogue.hpp"

using namespace drive;

namespace {

constexpr int width = 480, height = 270;
const std::string world_file = VDE_SOURCE_DIR "/worlds/countryside.toml";

double up_z(const vde::Quat& q) { return 1.0 - 2.0 * (q.x * q.x + q.y * q.y); }

std::unique_ptr<DriveApp> make_app(bool hide_cars) {
    Options o;
    o.vehicle = VDE_SOURCE_DIR "/vehicles/corvette_c5.toml";
    o.world = world_file;
    o.width = width;
    o.height = height;
    o.ai_cars = 3;
    o.hide_car = hide_cars;
    o.screenshot = "unused.png"; // headless: no devices
    vde::VehicleSettings car = vde::load_vehicle(o.vehicle);
    const CarMeshes meshes = load_car_meshes(car);
    return std::make_unique<DriveApp>(o, vde::load_world(o.world), std::move(car), meshes);
}

using demo_test::tap_key;

class DemoAiCars : public ::testing::Test {
protected:
    void SetUp() override {
        xvfb_ = std::make_unique<demo_test::Xvfb>();
        app_ = make_app(false);
    }
    void TearDown() override {
        app_.reset();
        xvfb_.reset();
    }
    void tap(SDL_Scancode sc, Uint16 mod = 0) { tap_key(*app_, sc, mod); }
    void frames(int n) {
        for (int i = 0; i < n; ++i) app_->advance(1.0 / 60.0);
    }
    std::unique_ptr<demo_test::Xvfb> xvfb_;
    std::unique_ptr<DriveApp> app_;
};

} // namespace

TEST_F(DemoAiCars, EachAiCarDrivesTheRoadLoopWithItsOwnMeshes) {
    const CarSession& session = app_->session();
    ASSERT_EQ(session.ai_count(), 3u) << app_->message();
    const vde::DrivePath road = vde::road_path(session.world(), session.world().roads.front().name);
    // The next three vehicles of the catalogue after the player's Corvette.
    const std::vector<std::string>& list = app_->catalogue();
    const std::size_t me = catalogue_index(list, app_->vehicle_file());
    for (std::size_t k = 0; k < 3; ++k) {
        const vde::VehicleSettings expected = vde::load_vehicle(list[(me + 1 + k) % list.size()]);
        EXPECT_EQ(session.ai_car(k).settings.name, expected.name);
        EXPECT_EQ(app_->ai_graphics(k).intact_body().vertices.size(), load_car_meshes(expected).body.vertices.size());
    }
    frames(10 * 60);
    for (std::size_t k = 0; k < 3; ++k) {
        const vde::VehicleState& s = session.ai_car(k).current.state;
        const vde::PathLocation at = road.locate({s.position.x, s.position.y});
        std::printf("[measured] AI car %zu (%s): %.0f m driven in 10 s, at %.1f km/h, %.2f m off the centre line\n", k + 1,
                    session.ai_car(k).settings.name.c_str(), s.distance_m, s.forward_speed_m_s * 3.6, at.offset_m);
        EXPECT_GT(s.distance_m, 40.0) << k;
        EXPECT_LT(std::abs(at.offset_m), 0.5 * road.width_m() + 1.0) << k; // on the paved road
        EXPECT_GT(up_z(s.orientation), 0.95) << k;
    }
    // The player's car stood still all along: nobody drove it.
    EXPECT_LT(session.current().state.distance_m, 0.5);
}

TEST_F(DemoAiCars, FMovesTheCameraFromCarToCarAndTheHudSaysWhichNAndShiftNAddAndRemove) {
    frames(3 * 60);
    EXPECT_EQ(app_->followed(), 0u);
    EXPECT_NE(app_->hud_inputs().vehicle_name.find("3 AI cars"), std::string::npos) << app_->hud_inputs().vehicle_name;
    for (std::size_t k = 1; k <= 3; ++k) {
        tap(SDL_SCANCODE_F);
        frames(30); // the chase camera settles behind it
        ASSERT_EQ(app_->followed(), k);
        const AiCar& ai = app_->session().ai_car(k - 1);
        EXPECT_EQ(app_->hud_inputs().vehicle_name.rfind("AI car " + std::to_string(k) + " of 3: " + ai.settings.name, 0), 0u)
            << app_->hud_inputs().vehicle_name;
        // The camera looks at that car: its CG lands in the middle third of the picture.
        RenderTarget target(width, height);
        app_->render_frame(target);
        const vde::Vec3 cg = ai.current.state.position;
        float px = 0, py = 0;
        ASSERT_TRUE(project_to_pixels(app_->view_proj(), {float(cg.x), float(cg.y), float(cg.z)}, width, height, px, py));
        EXPECT_NEAR(px, 0.5 * width, width / 6.0) << k;
        EXPECT_NEAR(py, 0.5 * height, height / 3.0) << k;
    }
    tap(SDL_SCANCODE_F);
    EXPECT_EQ(app_->followed(), 0u); // back to the player's car
    // A reset of the player's car rebuilds the simulation: the AI cars go on where they were.
    const vde::Vec3 was = app_->session().ai_car(0).current.state.position;
    const double speed = app_->session().ai_car(0).current.state.forward_speed_m_s;
    tap(SDL_SCANCODE_R);
    EXPECT_EQ(app_->session().ai_count(), 3u);
    EXPECT_NEAR(app_->session().ai_car(0).current.state.position.x, was.x, 0.5);
    EXPECT_NEAR(app_->session().ai_car(0).current.state.position.y, was.y, 0.5);
    EXPECT_NEAR(app_->session().ai_car(0).current.state.forward_speed_m_s, speed, 0.5);
    tap(SDL_SCANCODE_N);
    EXPECT_EQ(app_->session().ai_count(), 4u) << app_->message();
    frames(60);
    tap(SDL_SCANCODE_F, 0);
    tap(SDL_SCANCODE_N, KMOD_LSHIFT);
    tap(SDL_SCANCODE_N, KMOD_LSHIFT);
    EXPECT_EQ(app_->session().ai_count(), 2u);
    EXPECT_LE(app_->followed(), 2u);
}

// The AI car the camera follows is in the picture where its body projects: the same frame drawn
// by a second, identical app with the cars hidden (--hide-car) differs inside that car's box, and
// everything that differs belongs to one of the cars.
TEST(DemoAiCarsPicture, TheFollowedAiCarIsDrawnWhereItsBodyProjects) {
    demo_test::Xvfb xvfb;
    std::vector<std::uint8_t> pictures[2];
    M4 vp;
    std::vector<std::array<float, 4>> boxes; // each car's projected body box, px
    for (int hide = 0; hide < 2; ++hide) {
        auto app = make_app(hide == 1);
        for (int i = 0; i < 4 * 60; ++i) app->advance(1.0 / 60.0);
        tap_key(*app, SDL_SCANCODE_F); // the camera on AI car 1
        for (int i = 0; i < 60; ++i) app->advance(1.0 / 60.0);
        RenderTarget target(width, height);
        app->render_frame(target);
        pictures[hide] = target.read_pixels();
        if (hide == 1) continue;
        vp = app->view_proj();
        const CarSession& s = app->session();
        for (std::size_t k = 0; k <= s.ai_count(); ++k) {
            const vde::VehicleSettings& car = k == 0 ? s.vehicle() : s.ai_car(k - 1).settings;
            const CarPose pose = car_pose(car, k == 0 ? s.current() : s.ai_car(k - 1).current);
            const double front = car.front_axle().position_x_m + car.body.front_overhang_m;
            std::array<float, 4> b{1e9f, 1e9f, -1e9f, -1e9f};
            for (double x : {front, front - car.body.length_m})
                for (double y : {-0.5 * car.body.width_m - 0.2, 0.5 * car.body.width_m + 0.2})
                    for (double z : {0.0, car.body.height_m}) {
                        float px = 0, py = 0;
                        if (!project_to_pixels(vp, transform_point(pose.body, {float(x), float(y), float(z)}), width, height,
                                               px, py))
                            continue;
                        b = {std::min(b[0], px), std::min(b[1], py), std::max(b[2], px), std::max(b[3], py)};
                    }
            boxes.push_back({b[0] - 6, b[1] - 6, b[2] + 6, b[3] + 6});
        }
    }
    int in_followed = 0, in_some_car = 0, elsewhere = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4;
            const auto& a = pictures[0];
            const auto& b = pictures[1];
            if (std::max({std::abs(a[i] - b[i]), std::abs(a[i + 1] - b[i + 1]), std::abs(a[i + 2] - b[i + 2])}) < 40) continue;
            auto in = [&](const std::array<float, 4>& r) { return x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3]; };
            if (in(boxes[1])) ++in_followed;
            else if (std::any_of(boxes.begin(), boxes.end(), in)) ++in_some_car;
            else ++elsewhere;
        }
    const float area = (boxes[1][2] - boxes[1][0]) * (boxes[1][3] - boxes[1][1]);
    std::printf("[measured] AI car 1 followed: %d of its box's %.0f pixels are car, %d more in other cars' boxes, %d "
                "elsewhere\n",
                in_followed, area, in_some_car, elsewhere);
    EXPECT_GT(in_followed, 0.15 * area) << "the followed AI car is not in the picture";
    EXPECT_LT(elsewhere, 0.02 * (in_followed + in_some_car) + 20) << "car pixels outside every car's box";
}

// Each AI car has its own engine voice, fed its state and the AI's pedals (3D engine sound,
// issue 6); a removed car's voice goes with it. Without an audio device the voices map their
// inputs all the same, which is what is checked.
TEST_F(DemoAiCars, EachAiCarHasItsOwnEngineVoice) {
    SoundListener sound(*app_);
    for (int i = 0; i < 4 * 60; ++i) {
        app_->advance(1.0 / 60.0);
        sound.update(app_->session().current().state, app_->inputs(), 1.0 / 60.0);
    }
    ASSERT_EQ(sound.ai_voices(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const AiCar& ai = app_->session().ai_car(k);
        EXPECT_DOUBLE_EQ(sound.ai_voice(k).last_inputs().engine.rpm, ai.current.state.engine_rpm) << k;
        EXPECT_GT(ai.current.state.engine_rpm, 0.0) << k;
        EXPECT_NEAR(sound.ai_voice(k).last_inputs().speed_m_s, ai.current.state.forward_speed_m_s, 0.5) << k;
    }
    tap(SDL_SCANCODE_N, KMOD_LSHIFT);
    sound.update(app_->session().current().state, app_->inputs(), 1.0 / 60.0);
    EXPECT_EQ(sound.ai_voices(), 2u);
}

TEST(DemoAiCarsRun, VdeDriveWithAiCarsRunsHeadlessAndReportsThem) {
    demo_test::Xvfb xvfb;
    const std::string dir = demo_test::scratch_dir("ai_run");
    const demo_test::RunResult r = demo_test::run(demo_test::drive_exe() + " --ai-cars 2 --frames 120 --size 320x180 --screenshot " +
                                                  dir + "/shot.png --report " + dir + "/shot.txt");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/shot.png"));
    const auto report = demo_test::load_report(dir + "/shot.txt");
    EXPECT_EQ(demo_test::number(report, "ai_cars"), 2.0);
    EXPECT_EQ(report.at("followed"), "player");
    // Too many is refused before any window opens.
    EXPECT_EQ(demo_test::run(demo_test::drive_exe() + " --ai-cars 99 --frames 1 --screenshot " + dir + "/x.png").exit_code, 2);
}
