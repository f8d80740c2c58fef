"""`vde sweep --dask` hands the run to `python3 -m vde`: when it cannot, it says why (no Python,
no vde package, no Dask) with exit status 2, and a bad sweep file reads as it does without --dask.
None of these needs a cluster."""
import os
import shutil
import subprocess

import pytest


def write_sweep(root, tmp_path):
    path = tmp_path / "sweep.toml"
    path.write_text('[run]\nmaneuver = "brake"\nmodel = "analytic"\n'
                    f'vehicle = "{root}/vehicles/mini_cooper.toml"\n'
                    '[[parameters]]\nkey = "vehicle.brakes.max_torque_nm"\nvalues = [3000, 4000]\n')
    return str(path)


def vde_sweep(vde_cli, *args, **env):
    run_env = dict(os.environ)
    run_env.update(env)
    return subprocess.run([vde_cli, "sweep", *args], capture_output=True, text=True, env=run_env, timeout=120)


def test_no_python_is_a_clear_error(root, tmp_path, vde_cli):
    p = vde_sweep(vde_cli, write_sweep(root, tmp_path), "--dask", "tcp://127.0.0.1:9",
                  VDE_PYTHON=str(tmp_path / "no-python"))
    assert p.returncode == 2, p.stderr
    assert f"vde: error: vde sweep --dask: cannot run Python {tmp_path / 'no-python'}" in p.stderr
    assert "VDE_PYTHON" in p.stderr


def test_no_vde_package_beside_the_tool_is_a_clear_error(root, tmp_path, vde_cli):
    # A copy of the tool in a folder of its own has no python/ beside it.
    lone = tmp_path / "bin" / "vde"
    lone.parent.mkdir()
    shutil.copy(vde_cli, lone)
    p = vde_sweep(str(lone), write_sweep(root, tmp_path), "--dask", "tcp://127.0.0.1:9")
    assert p.returncode == 2, p.stderr
    assert "the Python package vde" in p.stderr and str(tmp_path / "bin" / "python") in p.stderr
    assert "VDE_PYTHONPATH" in p.stderr
    # Told where the package is, the copy finds it (and fails later, on the unreachable scheduler).
    build_python = os.path.join(os.path.dirname(vde_cli), "python")
    p = vde_sweep(str(lone), write_sweep(root, tmp_path), "--dask", "tcp://127.0.0.1:9", "--out",
                  str(tmp_path / "x.csv"), VDE_PYTHONPATH=build_python, PYTHONPATH=str(fake_no_dask(tmp_path)))
    assert p.returncode == 2 and "python3-distributed" in p.stderr, p.stderr


def fake_no_dask(tmp_path):
    # Packages named dask and distributed that fail to import, ahead of the real ones.
    fake = tmp_path / "fake"
    for name in ("dask", "distributed"):
        (fake / name).mkdir(parents=True, exist_ok=True)
        (fake / name / "__init__.py").write_text(f'raise ImportError("No module named {name!r} (test)")\n')
    return fake


def test_no_dask_is_a_clear_error(root, tmp_path, vde_cli):
    p = vde_sweep(vde_cli, write_sweep(root, tmp_path), "--dask", "tcp://127.0.0.1:9", "--out",
                  str(tmp_path / "x.csv"), PYTHONPATH=str(fake_no_dask(tmp_path)))
    assert p.returncode == 2, p.stderr
    assert "vde: error: --dask needs Dask distributed (Debian's python3-distributed)" in p.stderr
    assert "Traceback" not in p.stderr
    assert not (tmp_path / "x.csv").exists()


def test_a_bad_sweep_file_reads_the_same_with_dask(root, tmp_path, vde_cli):
    bad = tmp_path / "bad.toml"
    bad.write_text(f'[run]\nmaneuver = "brake"\nvehicle = "{root}/vehicles/mini_cooper.toml"\n'
                   '[[parameters]]\nkey = "vehicle.brakes.max_torque_nm"\nvalues = [3000, -4]\n')
    here = vde_sweep(vde_cli, str(bad))
    there = vde_sweep(vde_cli, str(bad), "--dask", "tcp://127.0.0.1:9")
    assert here.returncode == there.returncode == 2
    assert there.stderr == here.stderr and f"{bad}:6:" in there.stderr


@pytest.mark.parametrize("args", [["--jobs", "2"], []])
def test_dask_options_that_do_not_go_together(root, tmp_path, vde_cli, args):
    # --jobs is for local threads; --chunk-size is for Dask tasks.
    extra = ["--dask", "tcp://127.0.0.1:9", *args] if args else ["--chunk-size", "2"]
    p = vde_sweep(vde_cli, write_sweep(root, tmp_path), *extra)
    assert p.returncode == 2, p.stderr
    assert "vde: error:" in p.stderr
