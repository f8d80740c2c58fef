"""The terrain mesh, the telemetry CSV writer, compare_scenario and the settings checks."""
import csv
import subprocess

import numpy as np
import pytest

import vde


def test_the_terrain_mesh_is_the_ground_the_wheels_touch(root):
    world = vde.load_world(str(root / "worlds/hills.toml"))
    mesh = vde.terrain_mesh(world)
    v, t = mesh["vertices"], mesh["triangles"]
    assert (mesh["columns"], mesh["rows"]) == (257, 257)  # hills.png is 257 x 257 pixels
    assert v.shape == (257 * 257, 3) and v.dtype == np.float64
    assert t.shape == (2 * 256 * 256, 3) and t.dtype == np.uint32
    assert t.min() == 0 and t.max() == len(v) - 1
    assert not mesh["unbounded"]
    assert (v[:, 2].min(), v[:, 2].max()) == (mesh["min_height_m"], mesh["max_height_m"])
    assert 20.0 < mesh["max_height_m"] <= 40.0  # height_scale_m = 40
    # Row-major from the south-west corner, 800 m / 256 = 3.125 m apart.
    assert v[0, 0] == pytest.approx(-400.0) and v[0, 1] == pytest.approx(-400.0)
    assert v[1, 0] - v[0, 0] == pytest.approx(3.125) and v[257, 1] - v[0, 1] == pytest.approx(3.125)
    # Every triangle winds anticlockwise seen from above: its normal points up.
    a, b, c = v[t[:, 0]], v[t[:, 1]], v[t[:, 2]]
    assert np.all(np.cross(b - a, c - a)[:, 2] > 0.0)
    # The simulation's ground under each triangle's centroid is that triangle's plane, on the
    # steepest triangles, where another diagonal or an interpolated heightmap would differ.
    sim = vde.Simulation(world)
    steep = np.argsort(np.abs(np.cross(b - a, c - a)[:, 0]))[-20:]
    for k in steep:
        centre = (a[k] + b[k] + c[k]) / 3.0
        assert sim.terrain_height(centre[0], centre[1]) == pytest.approx(centre[2], abs=1e-4)


def test_a_plane_is_a_square_patch_marked_unbounded(root):
    mesh = vde.terrain_mesh(vde.load_world(str(root / "worlds/plane.toml")), plane_extent_m=100.0)
    assert mesh["unbounded"]
    v = mesh["vertices"]
    assert v[:, 0].max() - v[:, 0].min() == pytest.approx(100.0)
    assert np.all(v[:, 2] == 0.0)
    with pytest.raises(ValueError):
        vde.terrain_mesh(vde.load_world(str(root / "worlds/plane.toml")), plane_extent_m=0.0)


def test_run_scenario_csv_is_the_file_vde_run_writes(root, tmp_path, vde_cli):
    scenario = str(root / "scenarios/brake_100.toml")
    subprocess.run([vde_cli, "run", scenario, "--quiet", "--out", str(tmp_path / "cli.csv")], check=True,
                   capture_output=True)
    out = vde.run_scenario(vde.load_scenario(scenario), csv=str(tmp_path / "py.csv"))
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    with open(tmp_path / "py.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(out["telemetry"]["t_s"])
    assert [float(r["forward_speed_m_s"]) for r in rows] == list(out["telemetry"]["forward_speed_m_s"])


def test_the_telemetry_writer_writes_a_row_per_state(root, tmp_path):
    sim = vde.Simulation(vde.load_world(str(root / "worlds/plane.toml")))
    car = sim.add_vehicle(vde.load_vehicle(str(root / "vehicles/corvette_c5.toml")))
    sim.set_inputs(car, throttle=0.7, steering=0.1, gear=1, automatic=True)
    states = []
    path = tmp_path / "drive.csv"
    with vde.TelemetryCsv(str(path), wheel_count=4) as out:
        for _ in range(5):
            sim.step(50)
            states.append(sim.state(car))
            out.write(states[-1], throttle=0.7, steering=0.1)
        assert out.rows == 5
    with open(path) as f:
        rows = list(csv.reader(f))
    assert rows[0] == vde.TelemetryCsv.columns(4)
    assert "fl_load_n" in rows[0] and "w1_load_n" in vde.TelemetryCsv.columns(6)
    assert len(rows) == 6
    head = rows[0]
    # Numbers in their shortest exact form: they read back to the very doubles.
    for row, s in zip(rows[1:], states):
        assert float(row[head.index("t_s")]) == s.time_s
        assert float(row[head.index("x_m")]) == s.position.x
        assert float(row[head.index("fr_load_n")]) == s.wheels[1].normal_load_n
        assert float(row[head.index("throttle")]) == 0.7
    out.close()  # a second close does nothing
    with pytest.raises(ValueError):
        out.write(states[0])
    with pytest.raises(vde.FileError) as e:
        vde.TelemetryCsv(str(tmp_path / "no" / "such" / "dir.csv"))
    assert e.value.file.endswith("dir.csv")


def test_compare_scenario_sets_the_two_models_side_by_side(root):
    scenario = vde.load_scenario(str(root / "scenarios/brake_100.toml"), {"duration_s": 3.0})
    report = vde.compare_scenario(scenario)
    rows = {r["quantity"]: r for r in report["rows"]}
    ode = vde.run_scenario(scenario, model="ode", telemetry=False)["summary"]
    analytic = vde.run_scenario(scenario, model="analytic", telemetry=False)["summary"]
    assert rows["distance (m)"]["ode"] == ode["distance_m"]
    assert rows["distance (m)"]["analytic"] == analytic["distance_m"]
    assert rows["stopping distance (m)"]["ode"] == ode["stop_distance_m"]
    assert rows["max speed (km/h)"]["closed_form"] is None
    # No closed form: every row is informational.
    assert report["checks"] == 0 and all(r["check"] == "none" for r in report["rows"])
    assert "Corvette" in report["vehicle"]
    # Another car in the same scenario.
    mini = vde.compare_scenario(scenario, vehicle=vde.load_vehicle(str(root / "vehicles/mini_cooper.toml")))
    assert "Mini" in mini["vehicle"]
    assert {r["quantity"]: r for r in mini["rows"]}["distance (m)"]["ode"] != rows["distance (m)"]["ode"]


def test_validate_vehicle_checks_the_step_dependent_bounds(root):
    car = vde.load_vehicle(str(root / "vehicles/corvette_c5.toml"))
    vde.validate_vehicle(car)  # the default 2 ms step
    # A 39 kN/m front bar on 38 kg wheels is stable only up to about a 15.6 ms step.
    with pytest.raises(vde.FileError) as e:
        vde.validate_vehicle(car, step_s=0.02)
    assert (e.value.file, e.value.line, e.value.key) == (car.source_path, 0, "anti_roll_bars[1].rate_n_per_m")
    car.curb_mass_kg = -5.0
    with pytest.raises(vde.FileError) as e:
        vde.validate_vehicle(car)
    assert e.value.key == "body.curb_mass_kg"


def test_validate_world_checks_numbers_set_in_code(root):
    world = vde.load_world(str(root / "worlds/plane.toml"))
    vde.validate_world(world)
    world.friction_scale = -1.0
    with pytest.raises(vde.FileError) as e:
        vde.validate_world(world)
    assert (e.value.file, e.value.line, e.value.key) == (world.source_path, 0, "environment.friction_scale")
    # A Simulation checks the same.
    with pytest.raises(vde.FileError):
        vde.Simulation(world)
    world.friction_scale = 0.8
    vde.validate_world(world)
