"""vde.sweep on a real Dask cluster on loopback: a scheduler and two worker processes started here.
The cluster's results must equal the local run's bit for bit, a worker killed mid-sweep must lose
no point (its tasks run again on the other), `vde sweep --dask` (the C++ tool, which hands the
run to `python3 -m vde`) writes the bytes of the local `vde sweep`, and a stopped cluster sweep
run again keeps its finished points. Skipped without python3-distributed."""
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import vde

distributed = pytest.importorskip("distributed")


def write_sweep(root, tmp_path, maneuver="brake", model="analytic", count=6):
    path = tmp_path / "sweep.toml"
    values = ", ".join(str(3000 + 400 * i) for i in range(count))
    path.write_text(f'[run]\nmaneuver = "{maneuver}"\nmodel = "{model}"\n'
                    f'vehicle = "{root}/vehicles/mini_cooper.toml"\n'
                    f'[[parameters]]\nkey = "vehicle.brakes.max_torque_nm"\nvalues = [{values}]\n')
    return str(path)


@pytest.fixture
def client():
    # Loopback only, no dashboard; each worker a process of its own with one thread.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


def test_the_cluster_gives_the_local_runs_bits(root, tmp_path, client):
    path = write_sweep(root, tmp_path)
    local = vde.sweep(path, jobs=2)
    seen = []
    remote = vde.sweep(path, client=client, chunk_size=2, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(2, 6), (4, 6), (6, 6)]
    assert [p["point"] for p in remote["points"]] == list(range(6))
    assert remote["points"] == local["points"]
    assert all(p["ok"] for p in remote["points"])


def test_a_worker_killed_mid_sweep_loses_no_point(root, tmp_path, client):
    # ODE skidpads take long enough (about a second each here) to kill a worker among them.
    path = write_sweep(root, tmp_path, maneuver="skidpad", model="ode", count=8)
    pids = client.run(os.getpid)
    out = {}
    t = threading.Thread(target=lambda: out.update(vde.sweep(path, client=client, chunk_size=1)))
    t.start()
    # Kill a worker as soon as one is running a task, so the sweep is surely unfinished.
    deadline = time.monotonic() + 120
    busy = []
    while not busy and time.monotonic() < deadline:
        busy = [addr for addr, tasks in client.processing().items() if tasks]
        time.sleep(0.05)
    assert busy and t.is_alive()
    victim = pids[busy[0]]
    os.kill(victim, signal.SIGKILL)
    t.join(timeout=240)
    assert not t.is_alive()
    assert victim not in client.run(os.getpid).values()
    assert [p["point"] for p in out["points"]] == list(range(8))
    assert all(p["ok"] for p in out["points"])
    assert out["points"] == vde.sweep(path, jobs=2)["points"]


def test_python_m_vde_sweep_on_the_cluster_writes_the_bytes_of_vde_sweep(root, tmp_path, client, vde_cli):
    path = write_sweep(root, tmp_path)
    env = dict(os.environ)
    subprocess.run([vde_cli, "sweep", path, "-q", "--jobs", "2", "--out", str(tmp_path / "local.csv")],
                   check=True, env=env)
    p = subprocess.run([sys.executable, "-m", "vde", "sweep", path, "--dask", client.scheduler_info()["address"],
                        "--out", str(tmp_path / "dask.csv")], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "6 points (0 resumed, 0 failed)" in p.stdout
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()
    assert (tmp_path / "dask.json").read_bytes() == (tmp_path / "local.json").read_bytes()


def test_vde_sweep_dask_runs_on_the_cluster_and_writes_the_bytes_of_vde_sweep(root, tmp_path, client, vde_cli):
    path = write_sweep(root, tmp_path)
    address = client.scheduler_info()["address"]
    subprocess.run([vde_cli, "sweep", path, "-q", "--jobs", "2", "--out", str(tmp_path / "local.csv")], check=True)
    # Progress lines from the cluster run, as `vde sweep` prints them off a terminal.
    p = subprocess.run([vde_cli, "sweep", path, "--dask", address, "--chunk-size", "2", "--out", str(tmp_path / "dask.csv")],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert f"6 points (0 resumed, 0 failed)" in p.stdout and f"on the Dask cluster at {address} (2 workers)" in p.stdout
    assert "sweep: 6/6 points [####################]" in p.stderr and "ETA" in p.stderr
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()
    assert (tmp_path / "dask.json").read_bytes() == (tmp_path / "local.json").read_bytes()
    # Its journal is `vde sweep`'s: the local tool finds every point done.
    again = subprocess.run([vde_cli, "sweep", path, "-q", "--out", str(tmp_path / "dask.csv")], capture_output=True,
                           text=True, check=True)
    assert "6 points (6 resumed, 0 failed)" in again.stdout


def test_a_stopped_cluster_sweep_keeps_its_finished_points(root, tmp_path, client):
    path = write_sweep(root, tmp_path, count=8)
    journal = str(tmp_path / "sweep.csv.journal")

    class Stop(Exception):
        pass

    def stop_after_two(done, total):
        if done == 2:
            raise Stop  # as Ctrl-C in the middle of the sweep

    with pytest.raises(Stop):
        vde.sweep(path, client=client, journal=journal, chunk_size=1, progress=stop_after_two)
    kept = vde.read_sweep_journal(vde.load_sweep(path), journal)
    assert 2 <= len(kept) < 8
    seen = []
    again = vde.sweep(path, client=client, journal=journal, chunk_size=1, progress=lambda d, t: seen.append(d))
    assert again["resumed"] == len(kept)
    # Only the missing points went to the cluster: one chunk of one point each.
    assert seen == list(range(len(kept) + 1, 9))
    assert again["points"] == vde.sweep(path, jobs=2)["points"]
    # A third run has nothing left to do.
    assert vde.sweep(path, client=client, journal=journal)["resumed"] == 8


def count_points(journal):
    try:
        with open(journal) as f:
            return f.read().count("[[point]]")
    except FileNotFoundError:
        return 0


def test_vde_sweep_dask_killed_and_run_again_resumes(root, tmp_path, client, vde_cli):
    # ODE skidpads take long enough (about a second each here) to stop the run among them.
    path = write_sweep(root, tmp_path, maneuver="skidpad", model="ode", count=8)
    address = client.scheduler_info()["address"]
    out = str(tmp_path / "dask.csv")
    command = [vde_cli, "sweep", path, "--dask", address, "--chunk-size", "1", "-q", "--out", out]
    run = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while count_points(out + ".journal") < 2 and time.monotonic() < deadline and run.poll() is None:
        time.sleep(0.05)
    # `vde sweep` became Python (exec), so this is the sweep itself; SIGTERM stops it as Ctrl-C does.
    run.send_signal(signal.SIGTERM)
    stdout, stderr = run.communicate(timeout=60)
    assert run.returncode == 1, (stdout, stderr)
    assert "sweep stopped; the finished points are kept in" in stderr
    kept = count_points(out + ".journal")
    assert 2 <= kept < 8
    p = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert f"8 points ({kept} resumed, 0 failed)" in p.stdout
    subprocess.run([vde_cli, "sweep", path, "-q", "--jobs", "2", "--out", str(tmp_path / "local.csv")], check=True)
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()


def test_an_unreachable_scheduler_is_a_clear_error(root, tmp_path):
    path = write_sweep(root, tmp_path)
    # Port 9 (discard) on loopback: nothing listens, so the connection is refused at once.
    p = subprocess.run([sys.executable, "-m", "vde", "sweep", path, "--dask", "tcp://127.0.0.1:9",
                        "--connect-timeout-s", "2", "--out", str(tmp_path / "x.csv")],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert "vde: error: cannot reach the Dask scheduler at tcp://127.0.0.1:9" in p.stderr
    assert "Traceback" not in p.stderr
