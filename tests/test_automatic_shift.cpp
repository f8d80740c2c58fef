// The automatic box under full throttle from standstill: it goes up one gear at a time, each at
// its shift point, and never hunts back down. The fault it guards (issue 15): the Corvette and
// the TT went 1→2→3 within 0.33 s and 0.43 s. The cause was not the engine speed while the clutch
// locks, as the issue guessed: when the clutch re-engaged after the 1→2 shift the tyres spun
// up, traction control cut the engine's throttle to 0.46, and the box took that cut for the
// driver lifting and made its part-throttle upshift at 4356 rev/min in second.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "support/fixtures.hpp"
#include "vde/simulation.hpp"

namespace {

using vde::VehicleSettings;

// The file's full-load torque curve, linear between its points and flat beyond them, N·m.
double curve_torque(const VehicleSettings& v, double rpm) {
    const auto& c = v.engine.torque_curve;
    if (rpm <= c.front().rpm) return c.front().torque_nm;
    for (std::size_t i = 1; i < c.size(); ++i)
        if (rpm <= c[i].rpm)
            return c[i - 1].torque_nm + (rpm - c[i - 1].rpm) / (c[i].rpm - c[i - 1].rpm) * (c[i].torque_nm - c[i - 1].torque_nm);
    return c.back().torque_nm;
}

// The engine speed at which the box should leave gear g (1-based), rev/min: the lowest speed at
// which the next gear's wheel torque at the same road speed is the larger, or the limiter
// (99 % of redline) when the lower gear pulls harder all the way up.
double shift_point_rpm(const VehicleSettings& v, int g) {
    const double r = v.transmission.gear_ratios[static_cast<std::size_t>(g - 1)];
    const double r_next = v.transmission.gear_ratios[static_cast<std::size_t>(g)];
    const double top = 0.99 * v.engine.redline_rpm;
    for (double rpm = v.engine.idle_rpm; rpm < top; rpm += 1.0)
        if (rpm * r_next / r > v.engine.idle_rpm && curve_torque(v, rpm * r_next / r) * r_next > curve_torque(v, rpm) * r)
            return rpm;
    return top;
}

struct Upshift {
    int from = 0;
    double time_s = 0.0;
    double input_rpm = 0.0; // the gearbox input in the old gear the step before, from the driven wheels
};

struct FullThrottleRun {
    std::vector<Upshift> upshifts;
    bool downshifted = false;
};

FullThrottleRun full_throttle_run(const VehicleSettings& v, double seconds) {
    vde::Simulation sim(vde::test::plane_world());
    const vde::VehicleId id = sim.add_vehicle(v, {{0, 0, 0}, 0});
    vde::DriverInputs in;
    in.gear = 1;
    in.automatic = true;
    in.auto_clutch = true;
    in.throttle = 1.0;
    sim.set_inputs(id, in);
    const std::vector<int> driven = [&] {
        std::vector<int> w;
        int k = 0;
        for (const vde::AxleSettings& a : v.axles)
            for (int side = 0; side < a.wheel_count; ++side, ++k)
                if (a.driven) w.push_back(k);
        return w;
    }();
    FullThrottleRun run;
    vde::VehicleState before = sim.state(id);
    while (sim.time() < seconds) {
        sim.step();
        const vde::VehicleState now = sim.state(id);
        if (now.gear == before.gear + 1 && before.gear >= 1) {
            double spin = 0.0;
            for (int w : driven) spin += before.wheels[static_cast<std::size_t>(w)].spin_rad_s;
            spin /= static_cast<double>(driven.size());
            const double ratio = v.transmission.gear_ratios[static_cast<std::size_t>(before.gear - 1)] * v.transmission.final_drive_ratio;
            run.upshifts.push_back({before.gear, sim.time(), spin * ratio * 60.0 / (2.0 * std::numbers::pi)});
        } else if (now.gear < before.gear) {
            run.downshifted = true;
        }
        before = now;
    }
    return run;
}

class AutomaticShift : public testing::TestWithParam<std::string> {};

TEST_P(AutomaticShift, GoesUpOneGearAtATimeAtEachShiftPoint) {
    const VehicleSettings v = vde::test::shipped_vehicle(GetParam());
    const FullThrottleRun run = full_throttle_run(v, 40.0);
    ASSERT_GE(run.upshifts.size(), 3u);
    EXPECT_FALSE(run.downshifted) << "the box came down a gear under full throttle";
    for (std::size_t k = 0; k < run.upshifts.size(); ++k) {
        const Upshift& u = run.upshifts[k];
        EXPECT_EQ(u.from, static_cast<int>(k) + 1);
        const double due = shift_point_rpm(v, u.from);
        std::printf("[measured] %s %d->%d at %.2f s: gearbox input %.0f rev/min, shift point %.0f rev/min\n",
                    GetParam().c_str(), u.from, u.from + 1, u.time_s, u.input_rpm, due);
        // The input shaft reaches the shift point from below; earlier means the box shifted on
        // a speed the gear had not reached.
        EXPECT_GT(u.input_rpm, 0.95 * due) << u.from << "->" << u.from + 1;
    }
}

INSTANTIATE_TEST_SUITE_P(ShippedCars, AutomaticShift, testing::Values("corvette_c5", "audi_tt", "mini_cooper"));

} // namespace
