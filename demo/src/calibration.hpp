// The wheel calibration (`vde-drive --calibrate OUT.toml [--device-map BASE.toml]`): records
// each axis's range and whether it is inverted, and writes a mapping file (docs/input.md).
//
// It runs in steps, each sampling every axis of the joystick for a while:
//   1. rest: hands and feet off, so each axis's rest reading is known;
//   2. steering: turn the wheel to both locks;
//   3. throttle, 4. brake, 5. clutch: press that pedal to the floor and let it go.
// The axis that moved furthest from its rest in a step is that step's input (a step where no
// unassigned axis moved a quarter of SDL's full range is skipped: the device has no such pedal).
// A pedal's raw_min is its released reading and raw_max its floored one, so invert = true when
// the released reading is the higher one; the steering's raw_min is the lower end, and invert =
// true when the left lock reads higher (the steering step asks for the left lock first).
// Dead zones, curves, buttons and force feedback come from the base map if one is given.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <SDL2/SDL.h>

#include "device_map.hpp"

namespace drive {

enum class CalibrationStep { rest, steering, throttle, brake, clutch };
inline constexpr CalibrationStep calibration_steps[] = {CalibrationStep::rest, CalibrationStep::steering,
                                                        CalibrationStep::throttle, CalibrationStep::brake,
                                                        CalibrationStep::clutch};
const char* calibration_prompt(CalibrationStep step);

// The pure part: raw readings in, a map out.
class AxisCalibration {
public:
    explicit AxisCalibration(int axis_count);
    void begin(CalibrationStep step);
    void sample(const std::vector<int>& raw); // one reading of every axis, SDL's −32768..32767
    // The base map (its name, buttons, dead zones, curves, force feedback) with the calibrated axes.
    // Throws std::runtime_error naming the step when no axis moved while steering.
    DeviceMap result(const DeviceMap& base, const std::string& device_name) const;

private:
    struct Range {
        int lo = 32767, hi = -32768;
        int first = 0;   // the step's first reading
        int extreme = 0; // the reading furthest from rest in the step
        bool seen = false;
    };
    int axes_;
    std::vector<int> rest_;
    CalibrationStep step_ = CalibrationStep::rest;
    std::vector<std::vector<Range>> ranges_; // [step][axis]
    std::vector<int> left_;                  // steering step: the first reading far from rest, per axis
    std::vector<bool> left_seen_;
};

// The interactive driver: for every step, calls prompt(step, share of the step done 0..1) before
// each of `samples` readings `interval_ms` apart (the console prints the prompt; a test moves the
// virtual axes). Reads the joystick through SDL_JoystickUpdate and SDL_JoystickGetAxis.
using CalibrationPrompt = std::function<void(CalibrationStep, double)>;
DeviceMap calibrate_joystick(SDL_Joystick* joystick, const DeviceMap& base, const CalibrationPrompt& prompt,
                             int samples, int interval_ms);

// `vde-drive --calibrate OUT [--device-map BASE]`: waits up to 10 s for a joystick, runs the
// steps on the console (5 s each), writes OUT and prints it. Returns the exit code (0 written,
// 1 no device or a failed step, 2 a bad base map or an unwritable OUT).
int run_calibration(const std::string& out_path, const std::string& base_map);

} // namespace drive
