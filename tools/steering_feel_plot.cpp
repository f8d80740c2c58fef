// steering_feel_plot: the torque at the steering wheel against lateral acceleration for each
// vehicle file given, on the ODE car, as an SVG plot and a Markdown table (docs/input.md):
//
//   build/tools/steering_feel_plot docs/img/steering_torque_vs_ay.svg vehicles/*.toml
//
// Each car drives a flat, dry plane at a held speed while its steering ramps slowly (a quasi-
// steady ramp: the road-wheel angle grows 0.5°/s, slow against every car's yaw response), and
// the run stops past the peak lateral acceleration or when the car starts to spin. The torque
// is the one the driver's hands hold, −VehicleState::steering_torque_nm (positive in a left
// turn). A car without [steering.column] reports no torque and is listed as such.
// VDE_PLOT_DEBUG=1 in the environment says on stderr why each car's run ended.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "compare/svg_plot.hpp"
#include "vde/files.hpp"
#include "vde/simulation.hpp"

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double speed_m_s = 20.0;            // held speed, m/s (72 km/h: every shipped car reaches it)
constexpr double ramp_rad_s = 0.5 * pi / 180; // road-wheel angle ramp, rad/s
constexpr double settle_s = 10.0;             // straight running before the ramp (a truck's automatic box finds its gear), s
constexpr double max_ramp_s = 40.0;           // at most 20° of road-wheel angle, s
constexpr double sample_s = 0.25;             // one plotted point per this, s

struct Curve {
    std::string name, file;
    bool has_column = false;
    std::vector<double> ay, torque;
    double ratio = 0.0, assist = 0.0;
};

vde::WorldSettings plane() {
    vde::WorldSettings w;
    w.name = "steering feel plane";
    w.kind = vde::TerrainKind::flat_plane;
    w.gravity_m_s2 = 9.81;
    w.air_density_kg_m3 = 1.225;
    w.friction_scale = 1.0;
    w.body_friction = 0.5;
    return w;
}

Curve run(const std::string& path) {
    Curve c;
    c.file = std::filesystem::path(path).stem().string();
    const vde::VehicleSettings v = vde::load_vehicle(path);
    c.name = v.name;
    c.has_column = v.steering.column.has_value();
    if (c.has_column) {
        c.ratio = v.steering.column->steering_wheel_lock_rad / v.steering.lock_angle_rad;
        c.assist = v.steering.column->assist;
    }
    if (!c.has_column) return c;
    vde::Simulation sim(plane());
    const vde::VehicleId id = sim.add_vehicle(v, {});
    sim.set_velocity(id, speed_m_s);
    const double step_s = sim.step_size();
    double next_sample = settle_s, best_ay = 0.0, ay_sum = 0.0, t_sum = 0.0;
    int n = 0;
    while (sim.time() < settle_s + max_ramp_s) {
        const vde::VehicleState s = sim.state(id);
        vde::DriverInputs in;
        in.gear = 1;
        in.automatic = true;
        const double err = speed_m_s - s.forward_speed_m_s;
        in.throttle = std::clamp(0.3 + 0.5 * err, 0.0, 1.0);
        in.brake = std::clamp(-0.2 * err, 0.0, 1.0);
        const double ramp = std::max(0.0, sim.time() - settle_s) * ramp_rad_s;
        in.steering = std::min(1.0, ramp / v.steering.lock_angle_rad);
        sim.set_inputs(id, in);
        sim.step();
        const vde::VehicleState a = sim.state(id);
        if (sim.time() < settle_s) continue;
        ay_sum += a.lateral_accel_m_s2;
        t_sum += -a.steering_torque_nm;
        ++n;
        if (sim.time() + 0.5 * step_s < next_sample) continue;
        next_sample += sample_s;
        const double ay = ay_sum / n, torque = t_sum / n;
        ay_sum = t_sum = 0.0;
        n = 0;
        // Past the peak (the front tyres give up), slowing down, or a spin: the steady turn is over.
        const bool spinning = std::abs(a.angular_velocity.z) * speed_m_s > 1.5 * std::max(best_ay, 1.0) + 2.0;
        if (ay < best_ay - 0.3 || spinning || a.forward_speed_m_s < 0.8 * speed_m_s || in.steering >= 1.0) {
            if (std::getenv("VDE_PLOT_DEBUG"))
                std::fprintf(stderr, "%s: stop at t %.2f: ay %.2f best %.2f spin %d v %.2f steer %.3f\n", c.file.c_str(),
                             sim.time(), ay, best_ay, spinning, a.forward_speed_m_s, in.steering);
            break;
        }
        best_ay = std::max(best_ay, ay);
        c.ay.push_back(ay);
        c.torque.push_back(torque);
    }
    return c;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: steering_feel_plot OUT.svg VEHICLE.toml...\n");
        return 2;
    }
    try {
        std::vector<std::string> files(argv + 2, argv + argc);
        std::sort(files.begin(), files.end());
        vde::compare::Plot plot;
        plot.title = "Steering-wheel torque against lateral acceleration, 20 m/s, flat dry road (ODE car)";
        plot.x_label = "lateral acceleration, m/s²";
        plot.y_label = "torque held at the steering wheel, N·m";
        plot.legend = vde::compare::LegendCorner::top_left;
        plot.width_px = 820;
        plot.height_px = 520;
        std::printf("| Vehicle | Overall ratio | Assist | Torque at 2 m/s² (N·m) | at 4 m/s² (N·m) | Peak torque (N·m) at (m/s²) | Last point (m/s²) |\n");
        std::printf("|---|---|---|---|---|---|---|\n");
        int colour = 0;
        for (const std::string& f : files) {
            const Curve c = run(f);
            if (!c.has_column) {
                std::printf("| `%s` | — | — | no `[steering.column]`: no torque | | | |\n", c.file.c_str());
                continue;
            }
            const auto at = [&](double ay) -> std::string {
                for (std::size_t k = 1; k < c.ay.size(); ++k)
                    if (c.ay[k] >= ay && c.ay[k - 1] < ay) {
                        const double u = (ay - c.ay[k - 1]) / (c.ay[k] - c.ay[k - 1]);
                        char b[32];
                        std::snprintf(b, sizeof b, "%.2f", c.torque[k - 1] + u * (c.torque[k] - c.torque[k - 1]));
                        return b;
                    }
                return "—";
            };
            std::size_t peak = 0;
            for (std::size_t k = 0; k < c.torque.size(); ++k)
                if (c.torque[k] > c.torque[peak]) peak = k;
            std::printf("| `%s` | %.1f:1 | %.2f | %s | %s | %.2f at %.2f | %.2f |\n", c.file.c_str(), c.ratio, c.assist,
                        at(2.0).c_str(), at(4.0).c_str(), c.torque.empty() ? 0.0 : c.torque[peak],
                        c.ay.empty() ? 0.0 : c.ay[peak], c.ay.empty() ? 0.0 : c.ay.back());
            vde::compare::PlotSeries s;
            s.name = c.file;
            s.x = c.ay;
            s.y = c.torque;
            s.colour = vde::compare::palette(colour++);
            plot.series.push_back(s);
        }
        vde::compare::write_svg(plot, argv[1]);
        std::fprintf(stderr, "wrote %s\n", argv[1]);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "steering_feel_plot: %s\n", e.what());
        return 1;
    }
}
