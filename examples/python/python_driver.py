#!/usr/bin/env python3
"""A scenario driven by a controller written in Python instead of its keyframes: the scenario's
car on its world starts 3 m to the left of its start line (the line through its start point along
its start heading) and must join that line and hold 72 km/h, with a proportional-derivative
steering law and a proportional throttle/brake. The controller runs every 20 ms; the 2 ms physics
steps in between run in C++ (Simulation.step(10)), so Python's overhead is paid ten times less
often than the physics ticks.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/python_driver.py \\
        [--scenario scenarios/launch.toml] [--vehicle FILE] [--seconds 20]
"""
import argparse
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


class LaneKeeper:
    """Steers onto a straight line and holds a speed: what an "AI driver" of a game would do."""

    def __init__(self, x0, y0, heading, target_kmh):
        self.x0, self.y0, self.heading = x0, y0, heading
        self.target_m_s = target_kmh / 3.6

    def offset(self, state):
        """Signed distance from the line, left of its direction positive, m."""
        dx, dy = state.position.x - self.x0, state.position.y - self.y0
        return -math.sin(self.heading) * dx + math.cos(self.heading) * dy

    def inputs(self, state):
        q = state.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        # Aim at a point 15 m ahead on the line; steering is positive to the left.
        error = math.atan2(-self.offset(state), 15.0) + self.heading - yaw
        error = math.atan2(math.sin(error), math.cos(error))  # within a half turn
        steering = max(-1.0, min(1.0, 2.0 * error - 0.3 * state.angular_velocity.z))
        speed_error = self.target_m_s - state.forward_speed_m_s
        throttle = max(0.0, min(1.0, 0.4 * speed_error))
        brake = max(0.0, min(1.0, -0.2 * speed_error))
        return dict(throttle=throttle, brake=brake, steering=steering, gear=1, automatic=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "scenarios/launch.toml"),
                    help="its car, world and start; its keyframes are not used")
    ap.add_argument("--vehicle", help="another car than the scenario's")
    ap.add_argument("--seconds", type=float, default=20.0)
    args = ap.parse_args()
    import vde

    scenario = vde.load_scenario(args.scenario)
    sim = vde.Simulation(vde.load_world(scenario.world_path), step_s=scenario.step_s)
    h = scenario.start_yaw_rad
    driver = LaneKeeper(scenario.start_x_m, scenario.start_y_m, h, 72.0)
    car = sim.add_vehicle(vde.load_vehicle(args.vehicle or scenario.vehicle_path),
                          x=scenario.start_x_m - 3.0 * math.sin(h), y=scenario.start_y_m + 3.0 * math.cos(h),
                          z=scenario.start_z_m, yaw_rad=h)
    every = 10  # physics steps per controller tick
    ticks = int(round(args.seconds / (sim.step_size * every)))
    for k in range(ticks):
        state = sim.state(car)
        sim.set_inputs(car, **driver.inputs(state))
        sim.step(every)
        if k % int(1.0 / (sim.step_size * every)) == 0:
            print(f"t {state.time_s:5.1f} s  {state.speed_kmh:5.1f} km/h  offset {driver.offset(state):+6.2f} m")
    s = sim.state(car)
    print(f"{scenario.name}: after {s.time_s:.1f} s: {s.speed_kmh:.1f} km/h, {abs(driver.offset(s)):.2f} m from the line")


if __name__ == "__main__":
    main()
