"""vde.Simulation from Python: cars in and out, inputs, N steps per call, state and telemetry."""
import math

import numpy as np
import pytest

import vde


def corvette(root, **overrides):
    return vde.load_vehicle(str(root / "vehicles/corvette_c5.toml"), overrides)


def test_a_launch_gains_speed_and_records_numpy_arrays(root):
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
    car = sim.add_vehicle(corvette(root))
    sim.set_inputs(car, throttle=1.0, gear=1, automatic=True)
    t = sim.record(car, steps=1500, every=25)  # 3 s, a row every 50 ms
    assert isinstance(t["speed_kmh"], np.ndarray)
    assert t["speed_kmh"].shape == (60,)
    assert t["t_s"][-1] == pytest.approx(3.0)
    assert t["slip_ratio"].shape == (60, 4)
    assert 40.0 < t["speed_kmh"][-1] < 120.0
    assert np.all(np.diff(t["distance_m"]) >= 0.0)
    state = sim.state(car)
    assert state.time_s == pytest.approx(3.0)
    assert state.speed_kmh == pytest.approx(t["forward_speed_m_s"][-1] * 3.6)
    assert len(state.wheels) == 4 and state.gear >= 1


def test_step_n_is_the_same_as_n_single_steps(root):
    def run(chunks):
        sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
        car = sim.add_vehicle(corvette(root))
        sim.set_inputs(car, throttle=0.6, steering=0.2, gear=1, automatic=True)
        for n in chunks:
            sim.step(n)
        return sim.state(car)
    a, b = run([500]), run([1] * 500)
    assert (a.position.x, a.position.y, a.engine_rpm) == (b.position.x, b.position.y, b.engine_rpm)


def test_add_remove_and_teleport(root):
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")), model="analytic")
    a = sim.add_vehicle(corvette(root))
    b = sim.add_vehicle(vde.load_vehicle(str(root / "vehicles/mini_cooper.toml")), x=0.0, y=10.0)
    sim.step(10)
    sim.teleport(b, 100.0, 50.0, yaw_rad=math.pi / 2, forward_speed_m_s=10.0)
    sim.step(1)
    s = sim.state(b)
    assert s.position.x == pytest.approx(100.0, abs=2.0)
    assert s.velocity.y == pytest.approx(10.0, rel=0.05)
    sim.remove_vehicle(a)
    assert not sim.contains(a) and sim.contains(b)
    with pytest.raises(ValueError):
        sim.state(a)


def test_bad_arguments_are_value_errors(root):
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
    car = sim.add_vehicle(corvette(root))
    with pytest.raises(ValueError):
        sim.set_inputs(car, throttle=2.0)
    with pytest.raises(ValueError):
        vde.Simulation(vde.test_track(), model="lumped")


def test_overrides_change_the_car_through_the_files_checks(root):
    assert corvette(root, **{"body.curb_mass_kg": 1600.0}).curb_mass_kg == 1600.0
    with pytest.raises(vde.FileError) as e:
        corvette(root, **{"body.curb_mass_kg": -1.0})
    assert e.value.key == "body.curb_mass_kg"


def test_a_head_on_crash_crushes_both_fronts_and_repair_undoes_it(root):
    # Two Corvettes meet nose to nose at 28 km/h each: each front zone crushes about as a
    # barrier impact at 28 km/h (0.20 m, tests/test_car_crush.cpp); repair mends both.
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
    v = corvette(root)
    a = sim.add_vehicle(v, x=-20.0)
    b = sim.add_vehicle(v, x=20.0, yaw_rad=math.pi)
    sim.step(250)
    sim.teleport(a, -1.97, 0.0, forward_speed_m_s=28 / 3.6)
    sim.teleport(b, 1.97, 0.0, yaw_rad=math.pi, forward_speed_m_s=28 / 3.6)
    sim.step(500)
    for car in (a, b):
        s = sim.state(car)
        assert len(s.crush) == 5  # the file's zones: front, left, right, rear, roof
        assert s.crush[0].deepest_m == pytest.approx(0.20, abs=0.02)
        assert s.crush[0].residual_m > 0.15
        assert not s.engine_seized and not s.wheels[0].tyre_flat
    sim.repair(a)
    assert sim.state(a).crush[0].residual_m == 0.0
    assert sim.state(b).crush[0].residual_m > 0.15
