// The heads-up display (report 5.3.5): a speedometer whose needle moves smoothly, switchable
// between km/h and mph; a tachometer with its redline; the gear; the pedals; the frame time.
// Painted with imgui's draw lists, over the 3D picture.
#pragma once

#include <string>

#include "gl_math.hpp"
#include "needle.hpp"

struct ImDrawList;
struct ImFont;

namespace drive {

enum class SpeedUnit { kmh, mph };
double speed_in(SpeedUnit unit, double m_s);
const char* unit_label(SpeedUnit unit);

// Everything the HUD shows, gathered by the main loop each frame.
struct HudInputs {
    double speed_m_s = 0.0;     // forward speed (negative reversing; the needle shows magnitude)
    double engine_rpm = 0.0;
    double redline_rpm = 6000.0;
    std::string gear;           // "R", "N", "3", "D2"
    bool automatic = false;
    double throttle = 0, brake = 0, clutch = 0, steering = 0, handbrake = 0;
    double frame_ms = 0.0;      // real time of the last frame
    int physics_steps = 0;      // physics steps taken in the last frame
    double step_ms = 2.0;
    bool paused = false;
    std::string vehicle_name;
    std::string camera_name;
    std::string message;        // a transient note (car changed, settings applied, an error)
    std::string damage;         // the crash damage line (damage_text.hpp), empty when intact
    std::string assists;        // the gameplay preset and assists line (assist_text.hpp), empty: not shown
    std::string devices;        // gamepads and wheels being read, comma-separated
    bool force_feedback = false; // a wheel's motor is playing the steering torque
    bool force_clipping = false; // ... and the torque asks for more than the motor has
};

// Where the speedometer was drawn, in pixels from the top left: tests and --report read the
// needle's angle back from the picture with it.
struct HudLayout {
    float speedo_x = 0, speedo_y = 0, speedo_radius = 0;
    float tacho_x = 0, tacho_y = 0, tacho_radius = 0;
    DialGeometry speedo_dial, tacho_dial;
    double needle_speed = 0.0; // the value the speedometer needle shows, in the chosen unit
    // The red FORCE CLIPPING label, when shown (clip_w = 0 otherwise), pixels from the top left
    float clip_x = 0, clip_y = 0, clip_w = 0, clip_h = 0;
    double needle_rpm = 0.0;
};

// The needle's colour: a pure orange nothing else on the dial uses, so it can be found in a
// screenshot.
inline constexpr unsigned char needle_rgb[3] = {255, 140, 0};

class Hud {
public:
    // Moves the needles towards the state's values (call every frame, drawn or not).
    void update(const HudInputs& in, double dt_s);
    HudLayout draw(ImDrawList* list, ImFont* font, ImFont* big_font, const HudInputs& in, int width, int height) const;
    void set_unit(SpeedUnit u) { unit_ = u; }
    SpeedUnit unit() const { return unit_; }
    void toggle_unit() { unit_ = unit_ == SpeedUnit::kmh ? SpeedUnit::mph : SpeedUnit::kmh; }
    double speed_needle() const { return speed_.value(); } // in the chosen unit
    double rpm_needle() const { return rpm_.value(); }

private:
    SpeedUnit unit_ = SpeedUnit::kmh;
    SmoothedNeedle speed_{0.12}; // km/h always; converted when drawn, so a unit switch does not swing it
    SmoothedNeedle rpm_{0.08};
};

// Full scale of the speedometer: 300 km/h or 200 mph, enough for every bundled car.
double speedo_full_scale(SpeedUnit unit);
// Full scale of the tachometer: the redline rounded up to the next 1000 rpm, plus 1000.
double tacho_full_scale(double redline_rpm);

} // namespace drive
