"""AI drivers from Python: a path follower laps part of the oval, through Simulation.drive (all in
C++) or a Python loop, with the same bits either way."""
import math

import pytest

import vde


def start_on(track, sim, car):
    # On the start line, facing along the track.
    x, y = track.point_at(0.0)
    return sim.add_vehicle(car, x=x, y=y, yaw_rad=track.heading_at(0.0))


def test_a_path_follower_keeps_to_the_oval(root):
    world = vde.load_world(str(root / "worlds/plane.toml"))
    car = vde.load_vehicle(str(root / "vehicles/corvette_c5.toml"))
    track = vde.load_track(str(root / "worlds/tracks/oval.toml"))
    assert track.closed and track.width_m == 12.0
    assert track.length_m == pytest.approx(2 * 200.0 + 2 * math.pi * 60.0, rel=0.01)  # 777 m a lap
    sim = vde.Simulation(world)
    id_ = start_on(track, sim, car)
    ai = vde.PathFollower(track, car, world, limit_fraction=0.6)
    worst = 0.0
    for _ in range(40):  # 20 s from rest: the first straight's second half, the bend, the back straight
        sim.drive(id_, ai, 250, every=5)
        worst = max(worst, abs(ai.offset_m))
    # About 375 m round (the start line is station 0; the CG starts just behind it, at 776 m).
    assert 300.0 < ai.station_m < 700.0, ai.station_m
    assert worst < 2.0, worst  # within a sixth of the 12 m track of its centre line
    assert ai.target_speed_m_s > 10.0
    where = track.locate(sim.state(id_).position.x, sim.state(id_).position.y)
    assert where["station_m"] == pytest.approx(ai.station_m, abs=5.0)


def test_drive_is_the_python_loop_in_cpp(root):
    world = vde.load_world(str(root / "worlds/plane.toml"))
    car = vde.load_vehicle(str(root / "vehicles/mini_cooper.toml"))
    track = vde.DrivePath([(0, 0), (100, 0), (150, 50), (150, 150)], 8.0)
    assert not track.closed

    def run(in_cpp):
        sim = vde.Simulation(world)
        id_ = start_on(track, sim, car)
        ai = vde.PathFollower(track, car, world)
        if in_cpp:
            sim.drive(id_, ai, 6000, every=4)
        else:
            for _ in range(1500):
                inputs = ai.drive(sim.state(id_), 4 * sim.step_size)
                assert isinstance(inputs, vde.DriverInputs) and 0.0 <= inputs.throttle <= 1.0
                sim.set_inputs(id_, inputs)
                sim.step(4)
        s = sim.state(id_)
        return s.position.x, s.position.y, s.forward_speed_m_s

    a, b = run(True), run(False)
    assert a == b
    # 12 s from rest: along the 100 m straight and round the bend onto the northward leg.
    assert a[0] > 120.0 and a[1] > 10.0, a


def test_driver_inputs_are_plain_values(root):
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
    car = sim.add_vehicle(vde.load_vehicle(str(root / "vehicles/corvette_c5.toml")))
    inputs = vde.DriverInputs(throttle=1.0, gear=1, automatic=True)
    inputs.steering = 0.1
    sim.set_inputs(car, inputs)
    sim.step(1500)
    assert sim.state(car).speed_kmh > 40.0  # 3 s of full throttle
    with pytest.raises(ValueError):
        vde.DrivePath([(0, 0)], 8.0)  # one point is not a path
    with pytest.raises(vde.FileError):
        vde.load_track(str(root / "worlds/plane.toml"))
