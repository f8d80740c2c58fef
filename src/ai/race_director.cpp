// vde::RaceDirector: laps, lap times (crossings interpolated between steps), positions and
// incidents for cars on a closed track.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "vde/ai.hpp"

namespace vde {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double contact_repeat_s = 1.0; // a contact between the same two cars within this is the same incident, s
}

RaceDirector::RaceDirector(const DrivePath& track, int cars, int laps) : track_(track), laps_(laps) {
    if (!track.closed()) throw std::invalid_argument("RaceDirector: the track must be closed");
    if (cars < 1 || laps < 1) throw std::invalid_argument("RaceDirector: needs at least one car and one lap");
    cars_.resize(static_cast<std::size_t>(cars));
    for (Car& c : cars_) c.last_contact_s.assign(static_cast<std::size_t>(cars), -1e9);
}

void RaceDirector::update(double time_s, const std::vector<PlanePoint>& positions, const std::vector<double>& yaws_rad) {
    const double length = track_.length_m();
    const double dt = started_ ? time_s - last_update_s_ : 0.0;
    for (std::size_t i = 0; i < cars_.size(); ++i) {
        Car& c = cars_[i];
        if (!started_) {
            c.location = track_.locate(positions[i]);
            // Behind the line on the grid: a negative start.
            c.progress_m = std::remainder(c.location.station_m, length);
            c.last_line_time_s = time_s;
            continue;
        }
        const PathLocation was = c.location;
        c.location = track_.locate(positions[i], was.sample);
        const double previous = c.progress_m;
        c.progress_m += std::remainder(c.location.station_m - was.station_m, length);
        // Each crossing of the start line forwards ends a lap.
        const double next_line = length * (c.laps_done + 1);
        if (!c.finished && c.progress_m >= next_line && previous < next_line) {
            const double f = (next_line - previous) / (c.progress_m - previous);
            const double t = time_s - (1.0 - f) * dt;
            c.laps_s.push_back(t - c.last_line_time_s);
            c.last_line_time_s = t;
            ++c.laps_done;
            if (c.laps_done >= laps_) {
                c.finished = true;
                c.finish_s = t;
            }
        }
        const bool off = std::abs(c.location.offset_m) > 0.5 * track_.width_m();
        if (off && !c.off_track) incidents_.push_back({time_s, static_cast<int>(i), IncidentKind::off_track, -1, 0.0, c.location.station_m});
        c.off_track = off;
        const bool spun = std::abs(std::remainder(yaws_rad[i] - c.location.heading_rad, 2.0 * pi)) > 0.5 * pi;
        if (spun && !c.spun) incidents_.push_back({time_s, static_cast<int>(i), IncidentKind::spin, -1, 0.0, c.location.station_m});
        c.spun = spun;
    }
    last_update_s_ = time_s;
    started_ = true;
}

void RaceDirector::add_contact(double time_s, int car, int other_car, double impulse_n_s) {
    if (car < 0 || other_car < 0 || car >= static_cast<int>(cars_.size()) || other_car >= static_cast<int>(cars_.size())) return;
    const int a = std::min(car, other_car), b = std::max(car, other_car);
    double& last = cars_[static_cast<std::size_t>(a)].last_contact_s[static_cast<std::size_t>(b)];
    if (time_s - last < contact_repeat_s) {
        // The same incident: keep its largest impulse.
        for (auto it = incidents_.rbegin(); it != incidents_.rend(); ++it)
            if (it->kind == IncidentKind::contact && it->car == a && it->other_car == b) {
                it->impulse_n_s = std::max(it->impulse_n_s, impulse_n_s);
                break;
            }
        last = time_s;
        return;
    }
    last = time_s;
    incidents_.push_back({time_s, a, IncidentKind::contact, b, impulse_n_s,
                          cars_[static_cast<std::size_t>(a)].location.station_m});
}

bool RaceDirector::all_finished() const {
    return std::all_of(cars_.begin(), cars_.end(), [](const Car& c) { return c.finished; });
}

std::vector<CarRaceResult> RaceDirector::results() const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<CarRaceResult> r(cars_.size());
    for (std::size_t i = 0; i < cars_.size(); ++i) {
        const Car& c = cars_[i];
        r[i].lap_times_s = c.laps_s;
        r[i].finished = c.finished;
        r[i].total_time_s = c.finished ? c.finish_s : nan;
        r[i].distance_m = c.progress_m;
        r[i].best_lap_s = c.laps_s.empty() ? nan : *std::min_element(c.laps_s.begin(), c.laps_s.end());
    }
    std::vector<std::size_t> order(cars_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const Car& x = cars_[a];
        const Car& y = cars_[b];
        if (x.finished != y.finished) return x.finished;
        if (x.finished) return x.finish_s < y.finish_s;
        return x.progress_m > y.progress_m;
    });
    for (std::size_t p = 0; p < order.size(); ++p) r[order[p]].position = static_cast<int>(p) + 1;
    return r;
}

} // namespace vde
