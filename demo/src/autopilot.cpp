#include "autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vde/telemetry.hpp"

namespace drive {

std::vector<CoursePoint> default_course() {
    constexpr double pi = std::numbers::pi;
    constexpr double half = 150.0, radius = 60.0, step = 2.0;
    constexpr double straight_speed = 80.0 / 3.6, bend_speed = 50.0 / 3.6;
    std::vector<CoursePoint> c;
    // East straight, northbound along x = 0, y from -150 to +150 (the origin is its middle).
    for (double y = 0.0; y < half; y += step) c.push_back({0.0, y, straight_speed});
    // North bend, turning left around (-60, 150).
    for (double a = 0.0; a < pi; a += step / radius)
        c.push_back({-radius + radius * std::cos(a), half + radius * std::sin(a), bend_speed});
    // West straight, southbound along x = -120.
    for (double y = half; y > -half; y -= step) c.push_back({-2.0 * radius, y, straight_speed});
    // South bend, turning left around (-60, -150).
    for (double a = pi; a < 2.0 * pi; a += step / radius)
        c.push_back({-radius + radius * std::cos(a), -half + radius * std::sin(a), bend_speed});
    for (double y = -half; y < 0.0; y += step) c.push_back({0.0, y, straight_speed});
    // Brake before each bend rather than in it: the target falls over the 60 m before a bend.
    std::vector<CoursePoint> out = c;
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 1; k <= 30; ++k) {
            const CoursePoint& ahead = c[(i + k) % n];
            const double v = ahead.speed_m_s + (straight_speed - bend_speed) * double(k) / 30.0;
            out[i].speed_m_s = std::min(out[i].speed_m_s, v);
        }
    return out;
}

namespace {

// Pure pursuit needs the bicycle model's two axles: the steered one, and the line the car turns
// about, which is the middle of the unsteered axles (a truck's tandem pivots between its two).
// A two-axle car's are its front and rear axles.
double steered_axle_x(const vde::VehicleSettings& car) {
    for (const vde::AxleSettings& a : car.axles)
        if (a.steered) return a.position_x_m;
    return car.front_axle().position_x_m;
}

double pivot_axle_x(const vde::VehicleSettings& car) {
    double sum = 0.0;
    int n = 0;
    for (const vde::AxleSettings& a : car.axles)
        if (!a.steered) sum += a.position_x_m, ++n;
    return n > 0 ? sum / n : car.rear_axle().position_x_m;
}

} // namespace

Autopilot::Autopilot(std::vector<CoursePoint> course, const vde::VehicleSettings& car)
    : course_(std::move(course)), wheelbase_m_(steered_axle_x(car) - pivot_axle_x(car)),
      lock_rad_(car.steering.lock_angle_rad), front_axle_x_(steered_axle_x(car) - car.body.cg_position_m.x) {
    along_.resize(course_.size());
    for (std::size_t i = 1; i < course_.size(); ++i)
        along_[i] = along_[i - 1] + std::hypot(course_[i].x - course_[i - 1].x, course_[i].y - course_[i - 1].y);
    length_m_ = along_.back() + std::hypot(course_.front().x - course_.back().x, course_.front().y - course_.back().y);
}

vde::DriverInputs Autopilot::drive(const vde::VehicleState& s, double dt) {
    const std::size_t n = course_.size();
    const double yaw = vde::euler_angles(s.orientation).yaw_rad;
    const double cx = s.position.x, cy = s.position.y;
    // The nearest point, searched a little way on from the last one so a lap never skips back.
    double best = 1e300;
    std::size_t best_i = nearest_;
    for (std::size_t k = 0; k < 60; ++k) {
        const std::size_t i = (nearest_ + k) % n;
        const double d = std::hypot(course_[i].x - cx, course_[i].y - cy);
        if (d < best) {
            best = d;
            best_i = i;
        }
    }
    nearest_ = best_i;
    progress_m_ = along_[nearest_];

    // Pure pursuit from the rear axle: the arc through a point a speed-dependent distance ahead.
    const double v = std::max(0.0, s.forward_speed_m_s);
    const double lookahead = std::clamp(0.9 * v, 8.0, 30.0);
    std::size_t target = nearest_;
    for (std::size_t k = 0; k < n; ++k) {
        target = (nearest_ + k) % n;
        if (std::hypot(course_[target].x - cx, course_[target].y - cy) >= lookahead) break;
    }
    const double rear_back = wheelbase_m_ - front_axle_x_; // pivot axle behind the CG
    const double rx = cx - rear_back * std::cos(yaw), ry = cy - rear_back * std::sin(yaw);
    const double dx = course_[target].x - rx, dy = course_[target].y - ry;
    const double alpha = std::atan2(dy, dx) - yaw;
    const double ld = std::hypot(dx, dy);
    const double delta = std::atan2(2.0 * wheelbase_m_ * std::sin(alpha), ld);

    vde::DriverInputs in;
    in.automatic = true;
    in.auto_clutch = true;
    in.gear = 1;
    // A vehicle that cannot steer (a trailer has no lock) is driven straight, not with a NaN.
    in.steering = lock_rad_ > 0.0 ? std::clamp(delta / lock_rad_, -1.0, 1.0) : 0.0;
    // Speed: proportional with a little integral so the cruise holds on a grade.
    const double error = course_[nearest_].speed_m_s - v;
    speed_integral_ = std::clamp(speed_integral_ + error * dt, -5.0, 5.0);
    const double u = 0.25 * error + 0.05 * speed_integral_;
    in.throttle = std::clamp(u, 0.0, 1.0);
    in.brake = std::clamp(-0.15 * (error + 1.5), 0.0, 1.0);
    return in;
}

} // namespace drive
