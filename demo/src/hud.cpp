#include "hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <imgui.h>

namespace drive {

namespace {

constexpr double deg = std::numbers::pi / 180.0;
const ImU32 face = IM_COL32(18, 20, 26, 215);
const ImU32 rim = IM_COL32(150, 155, 165, 255);
const ImU32 white = IM_COL32(235, 235, 235, 255);
const ImU32 dim = IM_COL32(170, 170, 170, 255);
const ImU32 red = IM_COL32(220, 30, 30, 255);
const ImU32 needle = IM_COL32(needle_rgb[0], needle_rgb[1], needle_rgb[2], 255);

// A dial angle (degrees, anticlockwise, y up) at radius r from the centre, in screen pixels.
ImVec2 at(ImVec2 c, double angle_deg, float r) {
    return {c.x + r * float(std::cos(angle_deg * deg)), c.y - r * float(std::sin(angle_deg * deg))};
}

void centred_text(ImDrawList* l, ImFont* f, float size, ImVec2 p, ImU32 col, const char* text) {
    const ImVec2 s = f->CalcTextSizeA(size, 1e9f, 0.0f, text);
    l->AddText(f, size, {p.x - 0.5f * s.x, p.y - 0.5f * s.y}, col, text);
}

// One gauge: face, ticks every `minor` (long ones every `major`, numbered as value / label_div),
// an optional red band from `red_from`, and the needle at `value`.
void dial(ImDrawList* l, ImFont* f, ImVec2 c, float r, const DialGeometry& g, double minor, double major,
          double label_div, double red_from, double value, const char* caption) {
    l->AddCircleFilled(c, r, face, 64);
    l->AddCircle(c, r, rim, 64, std::max(2.0f, 0.025f * r));
    if (red_from < g.max_value) {
        // The redline band: a thick arc along the outside of the ticks.
        const float rr = 0.86f * r;
        l->PathClear();
        const double a0 = g.angle_deg(red_from), a1 = g.angle_deg(g.max_value);
        for (int i = 0; i <= 24; ++i) l->PathLineTo(at(c, a0 + (a1 - a0) * i / 24.0, rr));
        l->PathStroke(red, 0, 0.09f * r);
    }
    const int n = int(std::round(g.max_value / minor));
    for (int i = 0; i <= n; ++i) {
        const double v = i * minor;
        const bool is_major = std::fmod(v + 1e-9, major) < 1e-6;
        const double a = g.angle_deg(v);
        l->AddLine(at(c, a, is_major ? 0.74f * r : 0.80f * r), at(c, a, 0.92f * r), is_major ? white : dim,
                   is_major ? std::max(2.0f, 0.02f * r) : std::max(1.0f, 0.01f * r));
        if (is_major) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%g", v / label_div);
            centred_text(l, f, 0.14f * r, at(c, a, 0.60f * r), white, buf);
        }
    }
    centred_text(l, f, 0.10f * r, {c.x, c.y + 0.22f * r}, dim, caption);
    // The needle: a slim triangle from a little behind the hub to 0.85 r. Drawn opaque, in a
    // colour used nowhere else, so the angle can be measured from a screenshot.
    const double a = g.angle_deg(value);
    const ImVec2 tip = at(c, a, 0.85f * r);
    const ImVec2 b1 = at(c, a + 90.0, 0.035f * r), b2 = at(c, a - 90.0, 0.035f * r);
    l->AddTriangleFilled(tip, b1, b2, needle);
    l->AddCircleFilled(c, 0.09f * r, IM_COL32(60, 62, 70, 255), 24);
}

void bar(ImDrawList* l, ImVec2 p, ImVec2 size, double v, ImU32 col) {
    l->AddRectFilled(p, {p.x + size.x, p.y + size.y}, IM_COL32(20, 20, 24, 180));
    const float h = float(std::clamp(v, 0.0, 1.0)) * size.y;
    l->AddRectFilled({p.x, p.y + size.y - h}, {p.x + size.x, p.y + size.y}, col);
    l->AddRect(p, {p.x + size.x, p.y + size.y}, IM_COL32(120, 120, 130, 255));
}

} // namespace

double speed_in(SpeedUnit u, double m_s) { return u == SpeedUnit::kmh ? m_s * 3.6 : m_s * 3.6 / 1.609344; }
const char* unit_label(SpeedUnit u) { return u == SpeedUnit::kmh ? "km/h" : "mph"; }
double speedo_full_scale(SpeedUnit u) { return u == SpeedUnit::kmh ? 300.0 : 200.0; }
double tacho_full_scale(double redline) { return std::ceil(redline / 1000.0 + 1e-9) * 1000.0 + 1000.0; }

void Hud::update(const HudInputs& in, double dt) {
    speed_.update(std::abs(in.speed_m_s) * 3.6, dt);
    rpm_.update(in.engine_rpm, dt);
}

HudLayout Hud::draw(ImDrawList* l, ImFont* f, ImFont* big, const HudInputs& in, int width, int height) const {
    HudLayout out;
    const float w = float(width), h = float(height);
    const float r = std::clamp(0.17f * h, 55.0f, 230.0f);
    const ImVec2 speedo{w - 1.25f * r, h - 1.2f * r}, tacho{speedo.x - 2.3f * r, speedo.y};

    const double speed_value = unit_ == SpeedUnit::kmh ? speed_.value() : speed_.value() / 1.609344;
    out.speedo_dial.max_value = speedo_full_scale(unit_);
    dial(l, f, speedo, r, out.speedo_dial, unit_ == SpeedUnit::kmh ? 10.0 : 10.0, unit_ == SpeedUnit::kmh ? 40.0 : 20.0,
         1.0, 1e9, speed_value, unit_label(unit_));
    out.tacho_dial.max_value = tacho_full_scale(in.redline_rpm);
    dial(l, f, tacho, r, out.tacho_dial, 500.0, 1000.0, 1000.0, in.redline_rpm, rpm_.value(), "x1000 rpm");

    char buf[96];
    std::snprintf(buf, sizeof buf, "%.0f", std::abs(speed_in(unit_, in.speed_m_s)));
    centred_text(l, f, 0.22f * r, {speedo.x, speedo.y + 0.50f * r}, white, buf);
    centred_text(l, big, 0.36f * r, {tacho.x, tacho.y + 0.52f * r}, in.gear == "R" ? red : white, in.gear.c_str());
    centred_text(l, f, 0.09f * r, {tacho.x, tacho.y + 0.78f * r}, dim, in.automatic ? "automatic" : "manual");

    // The driver's controls as they ramp: throttle, brake, clutch, handbrake, and the steering.
    const float bw = 0.10f * r, bh = 0.8f * r, x0 = 0.25f * r, y0 = h - bh - 0.45f * r;
    const ImU32 cols[4] = {IM_COL32(60, 200, 80, 255), IM_COL32(220, 50, 50, 255), IM_COL32(70, 130, 230, 255),
                           IM_COL32(230, 200, 40, 255)};
    const double vals[4] = {in.throttle, in.brake, in.clutch, in.handbrake};
    const char* names[4] = {"W", "S", "C", "HB"};
    for (int i = 0; i < 4; ++i) {
        const ImVec2 p{x0 + i * 1.6f * bw, y0};
        bar(l, p, {bw, bh}, vals[i], cols[i]);
        centred_text(l, f, 0.1f * r, {p.x + 0.5f * bw, y0 + bh + 0.1f * r}, dim, names[i]);
    }
    const float sw = 6.0f * bw, sx = x0, sy = y0 - 0.25f * r;
    l->AddRectFilled({sx, sy}, {sx + sw, sy + 0.08f * r}, IM_COL32(20, 20, 24, 180));
    const float mid = sx + 0.5f * sw, pos = mid - float(in.steering) * 0.5f * sw; // steering left (+) moves left
    l->AddRectFilled({std::min(mid, pos), sy}, {std::max(mid, pos), sy + 0.08f * r}, IM_COL32(200, 200, 210, 255));
    l->AddLine({mid, sy - 3}, {mid, sy + 0.08f * r + 3}, white);

    // Top left: frame time first, because it is what tells whether the machine keeps up. A dark
    // strip behind keeps the text readable against a bright sky.
    const float line_h = 21.0f;
    const int lines = 2 + (in.devices.empty() ? 0 : 1) + (in.assists.empty() ? 0 : 1) + (in.damage.empty() ? 0 : 1) +
                      (in.message.empty() ? 0 : 1);
    // As wide as its longest line (the assists line of an arcade car is long), at least 720 px.
    float strip_w = 720.0f;
    for (const std::string* t : {&in.assists, &in.damage, &in.message})
        strip_w = std::max(strip_w, 24.0f + f->CalcTextSizeA(17.0f, 1e9f, 0.0f, t->c_str()).x);
    l->AddRectFilled({0, 0}, {std::min(w, strip_w), 14.0f + lines * line_h}, IM_COL32(0, 0, 0, 110));
    std::snprintf(buf, sizeof buf, "frame %.1f ms (%.0f fps)   physics %d x %.0f ms", in.frame_ms,
                  in.frame_ms > 0 ? 1000.0 / in.frame_ms : 0.0, in.physics_steps, in.step_ms);
    l->AddText(f, 17.0f, {12, 10}, white, buf);
    std::snprintf(buf, sizeof buf, "%s   camera: %s   F1: keys", in.vehicle_name.c_str(), in.camera_name.c_str());
    l->AddText(f, 17.0f, {12, 10 + line_h}, IM_COL32(205, 205, 205, 255), buf);
    float y = 10 + 2 * line_h;
    if (!in.devices.empty()) {
        // Which devices drive, and whether the motor saturates: a clipped force hides the road's
        // detail, so the driver should lower the map's gain.
        std::snprintf(buf, sizeof buf, "%s%s", in.devices.c_str(), in.force_feedback ? "   FFB" : "");
        l->AddText(f, 17.0f, {12, y}, IM_COL32(205, 205, 205, 255), buf);
        if (in.force_clipping) {
            const float x = 12 + f->CalcTextSizeA(17.0f, 1e9f, 0.0f, buf).x + 14.0f;
            const ImVec2 size = f->CalcTextSizeA(17.0f, 1e9f, 0.0f, "FORCE CLIPPING");
            l->AddRectFilled({x - 4, y - 1}, {x + size.x + 4, y + size.y + 1}, red);
            l->AddText(f, 17.0f, {x, y}, white, "FORCE CLIPPING");
            out.clip_x = x - 4;
            out.clip_y = y - 1;
            out.clip_w = size.x + 8;
            out.clip_h = size.y + 2;
        }
        y += line_h;
    }
    if (!in.assists.empty()) {
        l->AddText(f, 17.0f, {12, y}, IM_COL32(140, 220, 255, 255), in.assists.c_str());
        y += line_h;
    }
    if (!in.damage.empty()) {
        l->AddText(f, 17.0f, {12, y}, IM_COL32(255, 120, 100, 255), in.damage.c_str());
        y += line_h;
    }
    if (!in.message.empty()) l->AddText(f, 17.0f, {12, y}, IM_COL32(255, 220, 120, 255), in.message.c_str());
    if (in.paused) centred_text(l, big, 48.0f, {0.5f * w, 0.3f * h}, white, "PAUSED");

    out.speedo_x = speedo.x;
    out.speedo_y = speedo.y;
    out.speedo_radius = r;
    out.tacho_x = tacho.x;
    out.tacho_y = tacho.y;
    out.tacho_radius = r;
    out.needle_speed = speed_value;
    out.needle_rpm = rpm_.value();
    return out;
}

} // namespace drive
