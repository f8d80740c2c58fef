#include "drive_app.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <numbers>

#include <imgui.h>

#include "assist_text.hpp"
#include "car_renderable.hpp"
#include "damage_text.hpp"
#include "debug_vectors.hpp"
#include "frame_report.hpp"
#include "gear_selector.hpp"
#include "imgui_layer.hpp"
#include "input_merge.hpp"
#include "key_help_overlay.hpp"
#include "line_renderer.hpp"
#include "mesh_renderer.hpp"
#include "object_batches.hpp"
#include "object_renderer.hpp"
#include "render_target.hpp"
#include "screenshot.hpp"
#include "shadow.hpp"
#include "sky.hpp"
#include "surface_texture.hpp"
#include "terrain_renderer.hpp"
#include "vde/ai.hpp"
#include "vde/files.hpp"
#include "vde/terrain_mesh.hpp"
#include "vehicle_catalogue.hpp"

namespace drive {

DriveApp::DriveApp(const Options& o, vde::WorldSettings world, vde::VehicleSettings car, const CarMeshes& meshes)
    : options_(o), file_settings_(car), vehicle_file_(o.vehicle), catalogue_(vehicle_catalogue(o.vehicle)),
      fixed_(vde::SimulationConfig{}.step_s) {
    WindowOptions wo;
    wo.width = o.width;
    wo.height = o.height;
    wo.fullscreen = o.fullscreen;
    wo.headless = o.headless();
    wo.title = "VDE drive - " + car.name;
    window_ = std::make_unique<Window>(wo);
    imgui_ = std::make_unique<ImGuiLayer>(window_->sdl(), window_->context());
    sky_ = std::make_unique<Sky>();
    terrain_ = std::make_unique<TerrainRenderer>(vde::terrain_mesh(world), surface_texture(world));
    mesh_renderer_ = std::make_unique<MeshRenderer>();
    lines_ = std::make_unique<LineRenderer>();
    car_gfx_ = std::make_unique<CarRenderable>(meshes, car);
    shadow_ = std::make_unique<BlobShadow>();

    const vde::Pose start{{o.start_x_m, o.start_y_m, 0.0}, o.start_yaw_deg * std::numbers::pi / 180.0};
    session_ = std::make_unique<CarSession>(std::move(world), std::move(car), start);
    shown_ = session_->current();
    {
        const CarSession& session = *session_;
        ObjectBatches batches =
            build_object_batches(session.world(), [&session](int id) { return session.object_state(id); });
        for (const std::string& w : batches.warnings) std::cerr << "vde-drive: warning: " << w << "\n";
        object_warnings_ = std::move(batches.warnings);
        objects_ = std::make_unique<ObjectRenderer>(batches);
    }
    if (o.autopilot) autopilot_.emplace(default_course(), session_->vehicle());
    // The AI cars drive the world's first road (the default world's is its loop).
    if (!session_->world().roads.empty()) road_ = vde::road_path(session_->world(), session_->world().roads.front().name);
    if (o.race_laps > 0) start_race(o.race_laps, o.ai_cars);
    else
        for (int k = 0; k < o.ai_cars; ++k) add_ai_car();
    if (!o.trailer.empty()) toggle_trailer();

    cameras_.set_mode(o.camera);
    hud_.set_unit(o.unit);
    debug_lines_ = o.debug_lines;
    collision_ = o.collision_shapes;
    wireframe_ = o.wireframe;
    show_tuning_ = o.tuning;
    show_help_ = o.key_help;
    // Start in first gear with the automatic clutch, so W alone drives off; G gives the automatic.
    inputs_.gear = 1;
    inputs_.auto_clutch = true;
    // Devices are for people driving: a headless run's picture must not depend on what is plugged in.
    if (!o.headless() && !o.no_devices) {
        std::optional<DeviceMap> map;
        if (!o.device_map.empty()) map = load_device_map(o.device_map);
        devices_ = std::make_unique<DeviceInput>(std::move(map), shipped_device_maps(shipped_device_map_dir()));
    }
}

DriveApp::~DriveApp() {
    devices_.reset(); // force feedback off before anything else goes
    // GL objects go before the context they live in.
    car_gfx_.reset();
    ai_gfx_.clear();
    trailer_gfx_.reset();
    objects_.reset();
    shadow_.reset();
    lines_.reset();
    mesh_renderer_.reset();
    terrain_.reset();
    sky_.reset();
    imgui_.reset();
}

void DriveApp::set_message(std::string m) {
    message_ = std::move(m);
    message_until_s_ = clock_s_ + 4.0;
}

void DriveApp::handle_event(const SDL_Event& e) {
    if (e.type == SDL_QUIT) quit_ = true;
    if (devices_) {
        const auto a = devices_->handle(e);
        if (std::string m = devices_->take_message(); !m.empty()) set_message(std::move(m));
        if (a) on_action(*a);
    }
    if (imgui_->handle(e)) return; // typing into the panel, or dragging its sliders
    if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT) mouse_orbit_ = true;
    if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) mouse_orbit_ = false;
    if (e.type == SDL_MOUSEMOTION && mouse_orbit_ && cameras_.mode() == CameraMode::orbit)
        cameras_.orbit_drag(float(e.motion.xrel), float(e.motion.yrel));
    if (e.type == SDL_MOUSEWHEEL && cameras_.mode() == CameraMode::orbit) cameras_.orbit_zoom(float(e.wheel.y));
    if (const auto a = keyboard_.handle(e)) on_action(*a);
}

void DriveApp::on_action(Action a) {
    const int top = static_cast<int>(session_->vehicle().transmission.gear_ratios.size());
    switch (a) {
    case Action::quit: quit_ = true; break;
    case Action::shift_up: inputs_.gear = shift_lever(inputs_.gear, +1, top, inputs_.automatic); break;
    case Action::shift_down: inputs_.gear = shift_lever(inputs_.gear, -1, top, inputs_.automatic); break;
    case Action::toggle_gearbox:
        inputs_.automatic = !inputs_.automatic;
        // The automatic's lever has R, N and D only; the manual starts from the gear it is in.
        if (inputs_.automatic && inputs_.gear > 1) inputs_.gear = 1;
        if (!inputs_.automatic && inputs_.gear > 0) inputs_.gear = std::max(1, session_->current().state.gear);
        set_message(inputs_.automatic ? "automatic gearbox" : "manual gearbox");
        break;
    case Action::reset_car:
        session_->reset_onto_wheels();
        cameras_.snap();
        set_message("car reset onto its wheels");
        break;
    case Action::repair_car:
        session_->repair();
        set_message("car repaired");
        break;
    case Action::toggle_preset: {
        // Anything short of full arcade goes to arcade; arcade goes to simulation.
        const double blend = session_->vehicle().gameplay.preset_blend >= 1.0 ? 0.0 : 1.0;
        session_->set_gameplay_preset(blend);
        set_message("gameplay preset: " + preset_name(blend));
        break;
    }
    case Action::pause: paused_ = !paused_; break;
    case Action::add_ai_car:
        if (race_) set_message("no AI cars join a race once it is on");
        else add_ai_car();
        break;
    case Action::toggle_trailer: toggle_trailer(); break;
    case Action::remove_ai_car:
        if (race_) {
            set_message("no AI cars leave a race once it is on");
            break;
        }
        if (session_->ai_count() == 0) break;
        session_->remove_ai_car();
        ai_gfx_.pop_back();
        if (followed_ > session_->ai_count()) {
            followed_ = 0;
            cameras_.snap();
        }
        set_message(std::to_string(session_->ai_count()) + " AI cars");
        break;
    case Action::follow_next_car:
        followed_ = (followed_ + 1) % (session_->ai_count() + 1);
        cameras_.snap();
        set_message(followed_ == 0 ? "camera on your car"
                                   : "camera on AI car " + std::to_string(followed_) + ": " + followed_vehicle().name);
        break;
    case Action::next_vehicle:
    case Action::previous_vehicle: {
        const std::size_t n = catalogue_.size(), i = catalogue_index(catalogue_, vehicle_file_);
        choose_vehicle(a == Action::next_vehicle ? (i + 1) % n : (i + n - 1) % n);
        break;
    }
    case Action::help: show_help_ = !show_help_; break;
    case Action::camera_chase: cameras_.set_mode(CameraMode::chase); break;
    case Action::camera_hood: cameras_.set_mode(CameraMode::hood); break;
    case Action::camera_wheel: cameras_.set_mode(CameraMode::wheel); break;
    case Action::camera_side: cameras_.set_mode(CameraMode::side); break;
    case Action::camera_orbit: cameras_.set_mode(CameraMode::orbit); break;
    case Action::toggle_wireframe: wireframe_ = !wireframe_; break;
    case Action::toggle_collision: collision_ = !collision_; break;
    case Action::toggle_debug_lines: debug_lines_ = !debug_lines_; break;
    case Action::toggle_tuning: show_tuning_ = !show_tuning_; break;
    case Action::toggle_units: hud_.toggle_unit(); break;
    case Action::toggle_fullscreen: window_->toggle_fullscreen(); break;
    case Action::screenshot: {
        // Taken after the next frame is drawn, from what the window shows.
        const std::time_t t = std::time(nullptr);
        char name[64];
        std::strftime(name, sizeof name, "vde-drive-%Y%m%d-%H%M%S.png", std::localtime(&t));
        pending_screenshot_ = name;
        break;
    }
    default: {
        const int n = static_cast<int>(a) - static_cast<int>(Action::choose_vehicle_1);
        if (n >= 0 && n < 9 && static_cast<std::size_t>(n) < catalogue_.size()) choose_vehicle(static_cast<std::size_t>(n));
        break;
    }
    }
}

void DriveApp::choose_vehicle(std::size_t index) {
    const std::string& file = catalogue_[index];
    try {
        vde::VehicleSettings car = vde::load_vehicle(file);
        const CarMeshes meshes = load_car_meshes(car);
        session_->replace_vehicle(car, false);
        car_gfx_ = std::make_unique<CarRenderable>(meshes, car);
        file_settings_ = car;
        vehicle_file_ = file;
        tuning_.reset();
        if (autopilot_) autopilot_.emplace(default_course(), session_->vehicle());
        if (race_pilot_) race_pilot_.emplace(race_->track(), session_->vehicle(), session_->world());
        cameras_.snap();
        SDL_SetWindowTitle(window_->sdl(), ("VDE drive - " + car.name).c_str());
        set_message(meshes.warnings.empty() ? "now driving " + car.name + " (" + std::to_string(index + 1) + " of " +
                                                  std::to_string(catalogue_.size()) + ")"
                                            : meshes.warnings.front());
    } catch (const std::exception& e) {
        // A broken file while driving is a message, not the end of the session.
        set_message(std::string("cannot switch car: ") + e.what());
        std::cerr << "vde-drive: cannot switch car: " << e.what() << "\n";
    }
}

void DriveApp::add_ai_car() {
    if (!road_) {
        set_message("this world has no road for AI cars to drive");
        return;
    }
    if (session_->ai_count() >= static_cast<std::size_t>(max_ai_cars)) {
        set_message("at most " + std::to_string(max_ai_cars) + " AI cars");
        return;
    }
    // The next cars of the catalogue after the player's, so a few AI cars show several kinds.
    const std::size_t n = catalogue_.size();
    const std::string& file = catalogue_[(catalogue_index(catalogue_, vehicle_file_) + 1 + session_->ai_count()) % n];
    try {
        const vde::VehicleSettings car = vde::load_vehicle(file);
        const CarMeshes meshes = load_car_meshes(car);
        // 20 m or more ahead of the player along the road, clear of every car by a bus's length.
        const double station = session_->free_station(*road_, 20.0, 14.0);
        vde::PathFollowerSettings drive;
        drive.speed.limit_fraction = 0.5; // well inside the grip: traffic, not a race
        session_->add_ai_car(car, *road_, station, drive);
        ai_gfx_.push_back(std::make_unique<CarRenderable>(meshes, car));
        set_message("AI car " + std::to_string(session_->ai_count()) + ": " + car.name + " (F: follow it)");
    } catch (const std::exception& e) {
        set_message(std::string("cannot add an AI car: ") + e.what());
        std::cerr << "vde-drive: cannot add an AI car: " << e.what() << "\n";
    }
}

void DriveApp::start_race(int laps, int ai_cars) {
    if (!road_ || !road_->closed()) {
        set_message("no race: this world has no closed road");
        return;
    }
    // The grid as vde::run_race lays it: the player on pole, then the next cars of the catalogue.
    std::vector<vde::VehicleSettings> cars{session_->vehicle()};
    std::vector<CarMeshes> meshes;
    const std::size_t n = catalogue_.size(), me = catalogue_index(catalogue_, vehicle_file_);
    for (int k = 0; k < ai_cars; ++k) {
        const std::string& file = catalogue_[(me + 1 + static_cast<std::size_t>(k)) % n];
        try {
            vde::VehicleSettings car = vde::load_vehicle(file);
            meshes.push_back(load_car_meshes(car));
            cars.push_back(std::move(car));
        } catch (const std::exception& e) {
            std::cerr << "vde-drive: race: leaving out " << file << ": " << e.what() << "\n";
        }
    }
    const double spacing = grid_spacing_m(cars);
    const vde::DrivePath& track = *road_;
    session_->teleport_player(grid_pose(track, cars[0], 0, spacing));
    std::vector<std::string> names{cars[0].name};
    for (std::size_t k = 1; k < cars.size(); ++k) {
        session_->add_ai_racer(cars[k], track, grid_pose(track, cars[k], static_cast<int>(k), spacing));
        ai_gfx_.push_back(std::make_unique<CarRenderable>(meshes[k - 1], cars[k]));
        names.push_back(cars[k].name);
    }
    race_.emplace(track, names, laps);
    if (autopilot_) {
        autopilot_.reset();
        race_pilot_.emplace(track, session_->vehicle(), session_->world());
    }
    cameras_.snap();
    set_message(std::to_string(laps) + "-lap race against " + std::to_string(cars.size() - 1) + " AI car" +
                (cars.size() == 2 ? "" : "s") + ": wait for GO");
}

void DriveApp::toggle_trailer() {
    if (const auto& t = session_->trailer()) {
        const bool was_coupled = t->coupled;
        const std::string why = was_coupled ? session_->detach_trailer() : session_->reattach_trailer();
        if (!why.empty()) set_message(std::string(was_coupled ? "cannot detach the trailer: " : "cannot hitch the trailer: ") + why);
        else set_message(was_coupled ? "trailer detached (T hitches it again)" : "trailer hitched (T detaches it at rest)");
        return;
    }
    const std::string file = options_.trailer.empty() ? bundled_file(default_trailer) : options_.trailer;
    try {
        const vde::VehicleSettings trailer = vde::load_vehicle(file);
        const CarMeshes meshes = load_car_meshes(trailer);
        if (const std::string why = session_->add_trailer(trailer); !why.empty()) {
            set_message("cannot hitch a trailer: " + why);
            return;
        }
        trailer_gfx_ = std::make_unique<CarRenderable>(meshes, trailer);
        set_message("hitched: " + trailer.name + " (T detaches it at rest)");
    } catch (const std::exception& e) {
        set_message(std::string("cannot hitch a trailer: ") + e.what());
        std::cerr << "vde-drive: cannot hitch a trailer: " << e.what() << "\n";
    }
}

std::string DriveApp::trailer_text() const {
    const auto& t = session_->trailer();
    if (!t) return "";
    // The name to its first comma ("Touring caravan"): the line is short.
    const std::string name = t->settings.name.substr(0, t->settings.name.find(','));
    if (t->coupled) return "towing: " + name + " (T)";
    const double gap = session_->hitch_gap_m();
    char text[64];
    std::snprintf(text, sizeof text, "trailer %.1f m from the tow ball (T hitches)", gap);
    return std::isfinite(gap) ? text : "trailer standing";
}

const vde::VehicleSettings& DriveApp::followed_vehicle() const {
    return followed_ == 0 ? session_->vehicle() : session_->ai_car(followed_ - 1).settings;
}

CarSnapshot DriveApp::followed_snapshot() const {
    return followed_ == 0 ? shown_ : session_->ai_interpolated(followed_ - 1, fixed_.alpha());
}

void DriveApp::apply_tuning(const vde::VehicleSettings& settings) {
    try {
        session_->replace_vehicle(settings, true);
        tuning_.set_status("applied at t = " + std::to_string(session_->time_s()).substr(0, 6) + " s");
    } catch (const vde::FileError& e) {
        tuning_.set_status(std::string("not applied: ") + e.problem() + " (" + e.key() + ")");
    }
}

void DriveApp::advance(double frame_s) {
    clock_s_ += frame_s;
    if (!message_.empty() && clock_s_ > message_until_s_) message_.clear();
    if (pending_tuning_) {
        apply_tuning(*pending_tuning_);
        pending_tuning_.reset();
    }
    if (!paused_) {
        // Keyboard ramps run on real time; the autopilot is asked once per physics step below.
        ramps_.update(keyboard_.held(), frame_s);
        const auto& column = session_->vehicle().steering.column;
        const DeviceChannels dev = devices_ ? devices_->read(column ? column->steering_wheel_lock_rad : 0.0) : DeviceChannels{};
        merge_inputs(ramps_, dev, inputs_);
    }
    last_steps_ = fixed_.advance(paused_ ? 0.0 : frame_s);
    session_->begin_frame();
    for (int i = 0; i < last_steps_; ++i) {
        if (race_pilot_) {
            std::vector<vde::PathObstacle> others = session_->obstacles();
            others.erase(others.begin()); // itself
            inputs_ = race_pilot_->drive(session_->current().state, fixed_.step(), others);
        } else if (autopilot_) {
            const vde::DriverInputs a = autopilot_->drive(session_->current().state, fixed_.step());
            inputs_ = a;
        }
        vde::DriverInputs in = inputs_;
        if (race_ && race_->holding()) {
            in.throttle = 0.0; // the countdown holds every car
            in.brake = 1.0;
        }
        session_->step(in);
        if (race_) race_->after_step(*session_);
    }
    shown_ = session_->interpolated(fixed_.alpha());
    const bool running = session_->current().state.engine_running;
    if (engine_was_running_ && !running) set_message("engine stalled: hold E with the clutch pressed (or in neutral) to restart");
    engine_was_running_ = running;
    if (devices_) {
        // The jolts come from every physics step of the frame; the texture from the state it shows.
        const vde::VehicleSettings& car = session_->vehicle();
        const auto& col = car.steering.column;
        std::vector<vde::CollisionEvent> hits;
        for (const TimedCollision& c : session_->frame_collisions()) hits.push_back(c.event);
        devices_->feed_force(force_feedback_car(shown_.state, hits, session_->player_id(), car.body.curb_mass_kg,
                                                col ? col->mechanical_trail_m : 0.0, col ? col->scrub_radius_m : 0.0),
                             paused_);
    }

    // Listeners (the engine sound) hear the state the frame shows.
    if (!paused_)
        for (FrameListener* l : listeners_) l->update(shown_.state, inputs_, frame_s);

    HudInputs hi;
    hi.speed_m_s = shown_.state.forward_speed_m_s;
    hi.engine_rpm = shown_.state.engine_rpm;
    hud_.update(hi, paused_ ? 0.0 : frame_s);
    const CarPose pose = car_pose(followed_vehicle(), followed_snapshot());
    view_ = cameras_.update(followed_vehicle(), pose, frame_s,
                            [this](double x, double y) { return session_->terrain_height(x, y); });
    ++frame_count_;
}

HudInputs DriveApp::hud_inputs() const {
    HudInputs hi;
    const vde::VehicleSettings& car = session_->vehicle();
    hi.speed_m_s = shown_.state.forward_speed_m_s;
    hi.engine_rpm = shown_.state.engine_rpm;
    hi.redline_rpm = car.engine.redline_rpm;
    hi.automatic = inputs_.automatic;
    // The gearbox's own gear (the automatic picks it); the lever's when in R or N.
    hi.gear = gear_label(inputs_.gear <= 0 ? inputs_.gear : shown_.state.gear, inputs_.automatic);
    hi.throttle = inputs_.throttle;
    hi.brake = inputs_.brake;
    hi.clutch = inputs_.clutch;
    hi.steering = inputs_.steering;
    hi.handbrake = inputs_.handbrake;
    hi.frame_ms = frame_ms_;
    hi.physics_steps = last_steps_;
    hi.step_ms = session_->step_s() * 1000.0;
    hi.paused = paused_;
    hi.vehicle_name = car.name;
    hi.camera_name = camera_name(cameras_.mode());
    const std::size_t ai = session_->ai_count();
    if (followed_ > 0)
        hi.vehicle_name = "AI car " + std::to_string(followed_) + " of " + std::to_string(ai) + ": " + followed_vehicle().name +
                          "   (you: " + car.name + ")";
    else if (ai > 0)
        hi.vehicle_name = car.name + "   " + std::to_string(ai) + " AI car" + (ai == 1 ? "" : "s") + " (F follows one)";
    if (const std::string t = trailer_text(); !t.empty()) hi.vehicle_name += "   " + t;
    hi.message = message_;
    hi.damage = damage_text(car, shown_.state);
    hi.assists = assist_text(car.gameplay, shown_.state, inputs_);
    if (devices_) {
        for (const std::string& n : devices_->device_names()) hi.devices += (hi.devices.empty() ? "" : ", ") + n;
        hi.force_feedback = devices_->has_force_feedback();
        hi.force_clipping = devices_->force_clipping();
    }
    return hi;
}

void DriveApp::render_frame(RenderTarget& target) {
    const vde::VehicleSettings& car = session_->vehicle();
    const CarPose pose = car_pose(car, shown_);
    target.bind();
    const int w = target.width(), h = target.height();
    const M4 proj = perspective(view_.fov_y_rad, float(w) / float(std::max(1, h)), 0.1f, 3000.0f);
    const M4 vp = proj * view_.view();
    last_view_proj_ = vp;

    glClearColor(light_.horizon_colour.x, light_.horizon_colour.y, light_.horizon_colour.z, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sky_->draw(vp, view_.eye, light_);
    if (wireframe_) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    terrain_->draw(vp, view_.eye, light_);
    if (!objects_->empty()) {
        mesh_renderer_->begin(vp, view_.eye, light_);
        objects_->draw(*mesh_renderer_, vp, view_.eye, [this](int id) { return session_->object_state(id); });
        mesh_renderer_->end();
    }
    if (!options_.hide_car) {
        if (!wireframe_)
            shadow_->draw(vp, car, pose, light_, [this](double x, double y) { return session_->terrain_height(x, y); });
        car_gfx_->show_damage(shown_.state);
        mesh_renderer_->begin(vp, view_.eye, light_);
        car_gfx_->draw(*mesh_renderer_, pose);
        mesh_renderer_->end();
    }
    for (std::size_t k = 0; !options_.hide_car && k < ai_gfx_.size() && k < session_->ai_count(); ++k) {
        const vde::VehicleSettings& ai = session_->ai_car(k).settings;
        const CarSnapshot s = session_->ai_interpolated(k, fixed_.alpha());
        const CarPose p = car_pose(ai, s);
        if (!wireframe_)
            shadow_->draw(vp, ai, p, light_, [this](double x, double y) { return session_->terrain_height(x, y); });
        ai_gfx_[k]->show_damage(s.state);
        mesh_renderer_->begin(vp, view_.eye, light_);
        ai_gfx_[k]->draw(*mesh_renderer_, p);
        mesh_renderer_->end();
    }
    if (!options_.hide_car && trailer_gfx_ && session_->trailer()) {
        const vde::VehicleSettings& t = session_->trailer()->settings;
        const CarPose p = car_pose(t, session_->trailer_interpolated(fixed_.alpha()));
        if (!wireframe_) shadow_->draw(vp, t, p, light_, [this](double x, double y) { return session_->terrain_height(x, y); });
        mesh_renderer_->begin(vp, view_.eye, light_);
        trailer_gfx_->draw(*mesh_renderer_, p);
        mesh_renderer_->end();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (debug_lines_) add_debug_vectors(*lines_, car, shown_, pose);
    if (collision_) add_collision_shapes(*lines_, car, pose);
    lines_->draw(vp);

    // The 2D layer: HUD gauges, key list, tuning panel.
    imgui_->begin_frame(w, h, frame_ms_ / 1000.0);
    const HudInputs hi = hud_inputs();
    last_hud_ = hud_.draw(ImGui::GetBackgroundDrawList(), imgui_->gauge_font(), imgui_->big_font(), hi, w, h);
    last_race_ = race_ ? draw_race_overlay(ImGui::GetForegroundDrawList(), imgui_->big_font(), *race_, 0, w, h) : RaceOverlayLayout{};
    draw_key_help(&show_help_);
    if (auto edit = tuning_.draw(&show_tuning_, car, file_settings_)) pending_tuning_ = std::move(edit);
    imgui_->end_frame();

    if (!pending_screenshot_.empty()) {
        save_screenshot(target, pending_screenshot_);
        set_message("screenshot saved: " + pending_screenshot_);
        pending_screenshot_.clear();
    }
}

void DriveApp::save_screenshot(RenderTarget& target, const std::string& path) {
    write_png(path, target.width(), target.height(), target.read_pixels());
}

void DriveApp::write_report(RenderTarget& target) {
    FrameFacts f;
    f.frames = frame_count_;
    f.width = target.width();
    f.height = target.height();
    f.vehicle_file = vehicle_file_;
    f.vehicle_name = session_->vehicle().name;
    f.world_file = options_.world;
    f.camera = camera_name(cameras_.mode());
    f.snapshot = shown_;
    f.pose = car_pose(session_->vehicle(), shown_);
    f.view_proj = last_view_proj_;
    f.hud = last_hud_;
    f.unit = hud_.unit();
    f.gear = gear_label(inputs_.gear <= 0 ? inputs_.gear : shown_.state.gear, inputs_.automatic);
    if (autopilot_) f.autopilot_progress_m = autopilot_->progress_m();
    f.ai_cars = static_cast<int>(session_->ai_count());
    f.followed = followed_ == 0 ? "player" : "ai " + std::to_string(followed_);
    if (const auto& t = session_->trailer()) f.trailer = t->coupled ? "coupled" : "standing";
    if (race_) {
        f.race_phase = race_->phase() == RaceMode::Phase::countdown ? "countdown"
                       : race_->phase() == RaceMode::Phase::racing  ? "racing"
                                                                    : "finished";
        for (const vde::CarRaceResult& c : race_->results()) {
            f.race_positions.push_back(c.position);
            f.race_totals_s.push_back(c.total_time_s);
        }
    }
    write_frame_report(options_.report, f, session_->vehicle());
}

int DriveApp::run() {
    using clock = std::chrono::steady_clock;
    const bool headless = options_.headless();
    // Headless frames go to an offscreen target of exactly the asked size.
    std::unique_ptr<RenderTarget> offscreen;
    RenderTarget screen;
    if (headless) offscreen = std::make_unique<RenderTarget>(options_.width, options_.height);
    auto last = clock::now();
    while (!quit_) {
        const auto now = clock::now();
        const double real_s = std::chrono::duration<double>(now - last).count();
        last = now;
        const double frame_s = headless ? headless_frame_s : real_s;
        SDL_Event e;
        while (SDL_PollEvent(&e)) handle_event(e);
        advance(frame_s);
        const bool last_frame = options_.frames > 0 && frame_count_ >= options_.frames;
        if (headless) {
            // Only the last frame is drawn: the picture is the point, and software GL is slow.
            if (last_frame) {
                // Twice: imgui sizes a new window (the key list) on its first frame and shows it on
                // the next. Nothing advances between the two.
                render_frame(*offscreen);
                render_frame(*offscreen);
                save_screenshot(*offscreen, options_.screenshot);
                std::cout << "vde-drive: wrote " << options_.screenshot << " (" << options_.width << "x"
                          << options_.height << ", " << frame_count_ << " frames, t = " << shown_.state.time_s
                          << " s, " << std::abs(shown_.state.forward_speed_m_s) * 3.6 << " km/h)\n";
            }
        } else {
            int w = 0, h = 0;
            window_->drawable_size(w, h);
            screen.resize(w, h);
            render_frame(screen);
            window_->swap();
        }
        if (last_frame) {
            if (!options_.report.empty()) write_report(headless ? *offscreen : screen);
            break;
        }
        frame_ms_ = headless ? headless_frame_s * 1000.0 : real_s * 1000.0;
    }
    return 0;
}

} // namespace drive
