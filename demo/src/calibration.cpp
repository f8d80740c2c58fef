#include "calibration.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "vde/errors.hpp"

namespace drive {
namespace {

constexpr int moved = 16384; // a quarter of SDL's full range, 65535: a real press, not noise

int step_index(CalibrationStep s) { return static_cast<int>(s); }

} // namespace

const char* calibration_prompt(CalibrationStep step) {
    switch (step) {
    case CalibrationStep::rest: return "hands off the wheel, feet off the pedals";
    case CalibrationStep::steering: return "turn the wheel to the LEFT lock, then to the RIGHT lock, then back to the centre";
    case CalibrationStep::throttle: return "press the THROTTLE to the floor and let it go (nothing if there is none)";
    case CalibrationStep::brake: return "press the BRAKE to the floor and let it go (nothing if there is none)";
    case CalibrationStep::clutch: return "press the CLUTCH to the floor and let it go (nothing if there is none)";
    }
    return "";
}

AxisCalibration::AxisCalibration(int axis_count)
    : axes_(axis_count), rest_(axis_count, 0), ranges_(std::size(calibration_steps), std::vector<Range>(axis_count)),
      left_(axis_count, 0), left_seen_(axis_count, false) {}

void AxisCalibration::begin(CalibrationStep step) { step_ = step; }

void AxisCalibration::sample(const std::vector<int>& raw) {
    std::vector<Range>& r = ranges_[step_index(step_)];
    for (int a = 0; a < axes_ && a < static_cast<int>(raw.size()); ++a) {
        const int v = raw[a];
        Range& x = r[a];
        if (!x.seen) {
            x.first = x.extreme = v;
            x.seen = true;
        }
        x.lo = std::min(x.lo, v);
        x.hi = std::max(x.hi, v);
        if (step_ == CalibrationStep::rest) {
            rest_[a] = v; // the last reading at rest: the hands are surely off by then
            continue;
        }
        if (std::abs(v - rest_[a]) > std::abs(x.extreme - rest_[a])) x.extreme = v;
        if (step_ == CalibrationStep::steering && !left_seen_[a] && std::abs(v - rest_[a]) > moved) {
            left_[a] = v;
            left_seen_[a] = true;
        }
    }
}

DeviceMap AxisCalibration::result(const DeviceMap& base, const std::string& device_name) const {
    DeviceMap m = base;
    if (m.name.empty()) m.name = device_name;
    if (m.match.empty()) m.match = {device_name};
    std::vector<bool> taken(axes_, false);
    // The unassigned axis that moved furthest from rest in a step, or -1.
    const auto pick = [&](CalibrationStep s) {
        int best = -1, best_travel = moved;
        for (int a = 0; a < axes_; ++a) {
            const Range& x = ranges_[step_index(s)][a];
            if (taken[a] || !x.seen) continue;
            const int travel = std::max(std::abs(x.hi - rest_[a]), std::abs(x.lo - rest_[a]));
            if (travel > best_travel) {
                best = a;
                best_travel = travel;
            }
        }
        if (best >= 0) taken[best] = true;
        return best;
    };
    const int steer = pick(CalibrationStep::steering);
    if (steer < 0)
        throw std::runtime_error("calibration: no axis moved while steering (step 2): is the wheel plugged in and turned lock to lock?");
    const Range& s = ranges_[step_index(CalibrationStep::steering)][steer];
    AxisSpec st = base.steering.index == steer || !base.steering.mapped() ? base.steering : AxisSpec{};
    st.index = steer;
    st.raw_min = std::min(s.lo, rest_[steer]);
    st.raw_max = std::max(s.hi, rest_[steer]);
    st.invert = left_[steer] > rest_[steer]; // the left lock read on the high side
    m.steering = st;
    const auto pedal = [&](CalibrationStep step, AxisSpec& out) {
        const int a = pick(step);
        const AxisSpec keep = out;
        out = AxisSpec{};
        if (a < 0) return;
        const Range& r = ranges_[step_index(step)][a];
        out.dead_zone = keep.dead_zone;
        out.curve = keep.curve;
        out.index = a;
        out.raw_min = std::min(r.lo, rest_[a]);
        out.raw_max = std::max(r.hi, rest_[a]);
        // Released is the rest reading: at the high end, the pedal reads backwards.
        out.invert = std::abs(rest_[a] - out.raw_max) < std::abs(rest_[a] - out.raw_min);
    };
    pedal(CalibrationStep::throttle, m.throttle);
    pedal(CalibrationStep::brake, m.brake);
    pedal(CalibrationStep::clutch, m.clutch);
    m.pedals = AxisSpec{}; // calibrated pedals are separate axes
    // A base map's handbrake axis stays only if the calibration did not give that axis to another input.
    if (m.handbrake.mapped() && (m.handbrake.index >= axes_ || taken[m.handbrake.index])) m.handbrake = AxisSpec{};
    return m;
}

DeviceMap calibrate_joystick(SDL_Joystick* joystick, const DeviceMap& base, const CalibrationPrompt& prompt,
                             int samples, int interval_ms) {
    const int axes = SDL_JoystickNumAxes(joystick);
    if (axes <= 0) throw std::runtime_error("calibration: the device reports no axes");
    AxisCalibration cal(axes);
    std::vector<int> raw(axes);
    for (CalibrationStep step : calibration_steps) {
        cal.begin(step);
        for (int k = 0; k < samples; ++k) {
            prompt(step, samples > 1 ? double(k) / (samples - 1) : 1.0);
            SDL_JoystickUpdate();
            for (int a = 0; a < axes; ++a) raw[a] = SDL_JoystickGetAxis(joystick, a);
            cal.sample(raw);
            if (interval_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(interval_ms));
        }
    }
    const char* name = SDL_JoystickName(joystick);
    return cal.result(base, name ? name : "joystick");
}

int run_calibration(const std::string& out_path, const std::string& base_map) {
    DeviceMap base;
    base.name.clear();
    if (!base_map.empty()) {
        try {
            base = load_device_map(base_map);
        } catch (const vde::FileError& e) {
            std::cerr << "vde-drive: " << e.what() << "\n";
            return 2;
        }
    }
    if (SDL_Init(SDL_INIT_JOYSTICK) != 0) {
        std::cerr << "vde-drive: --calibrate: SDL's joystick subsystem did not start: " << SDL_GetError() << "\n";
        return 1;
    }
    SDL_Joystick* j = nullptr;
    for (int wait = 0; wait < 100 && !j; ++wait) {
        SDL_JoystickUpdate();
        if (SDL_NumJoysticks() > 0) j = SDL_JoystickOpen(0);
        else std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!j) {
        std::cerr << "vde-drive: --calibrate: no wheel or joystick found in 10 s (ls /dev/input/js*)\n";
        SDL_Quit();
        return 1;
    }
    std::cout << "calibrating " << SDL_JoystickName(j) << " (" << SDL_JoystickNumAxes(j) << " axes), 5 s a step\n";
    int shown = -1;
    const auto prompt = [&](CalibrationStep s, double) {
        if (static_cast<int>(s) == shown) return;
        shown = static_cast<int>(s);
        std::cout << "step " << shown + 1 << "/5: " << calibration_prompt(s) << std::endl;
    };
    int code = 0;
    try {
        const DeviceMap m = calibrate_joystick(j, base, prompt, 500, 10);
        const std::string text = device_map_toml(m);
        std::ofstream out(out_path);
        out << "# Written by vde-drive --calibrate" << (base_map.empty() ? "" : " from " + base_map) << "\n" << text;
        out.close();
        if (!out) {
            std::cerr << "vde-drive: --calibrate: cannot write " << out_path << "\n";
            code = 2;
        } else {
            std::cout << text << "written to " << out_path << "; use it with vde-drive --device-map " << out_path << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "vde-drive: " << e.what() << "\n";
        code = 1;
    }
    SDL_JoystickClose(j);
    SDL_Quit();
    return code;
}

} // namespace drive
