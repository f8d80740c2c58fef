"""vde.sweep: a sweep file's points on local threads, or on a Dask distributed cluster."""
import time

from . import _vde


def _as_spec(spec):
    return _vde.load_sweep(spec) if isinstance(spec, str) else spec


def _run_chunk(path, indices):
    # Runs in a Dask worker process: it loads the sweep file itself (a SweepSpec does not
    # pickle), so every worker needs the files at the same paths, as on one machine or a shared
    # file system.
    from vde import _vde as worker_vde
    return worker_vde.run_sweep_points(worker_vde.load_sweep(path), list(indices))


def sweep(spec, *, jobs=1, journal="", client=None, chunk_size=None, retries=2, progress=None):
    """Runs every point of a sweep (a file path or a SweepSpec) and returns the results as
    {"name", "parameters", "points": [{"point", "values", "ok", "metrics", "error"}], "resumed",
    "wall_time_s"}.

    Without a client the points run on `jobs` threads here. With a dask.distributed Client,
    chunks of points run as tasks on its workers and a task lost with its worker is retried
    elsewhere; the results are the same bits. Either way a `journal` file keeps every finished
    point as it arrives, so a stopped sweep run again runs only the missing points (the journal
    is `vde sweep`'s: a sweep begun on threads may finish on a cluster). `progress(done, total)`
    is called as each chunk's results arrive (cluster runs only; done counts resumed points).
    """
    spec = _as_spec(spec)
    if client is None:
        return _vde.run_sweep(spec, jobs=jobs, journal=journal)
    if not spec.source_path:
        raise ValueError("a Dask sweep needs a spec loaded from a file (its workers load it again)")
    start = time.monotonic()
    count = len(spec)
    done = {}
    writer = None
    if journal:
        # Read before the writer opens it: a journal of another sweep is refused untouched.
        done = {p["point"]: p for p in _vde.read_sweep_journal(spec, journal)}
        writer = _vde.SweepJournal(journal)
    resumed = len(done)
    todo = [i for i in range(count) if i not in done]
    if chunk_size is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunk_size = max(1, len(todo) // (4 * workers))
    chunks = [todo[i:i + chunk_size] for i in range(0, len(todo), chunk_size)]
    # pure=False: a chunk is a simulation to run, not a value Dask may take from its cache.
    futures = client.map(_run_chunk, [spec.source_path] * len(chunks), chunks, retries=retries, pure=False)
    from distributed import as_completed
    try:
        # Results stream back chunk by chunk as workers finish them, in whatever order; each is
        # in the journal before the next is waited for.
        for future in as_completed(futures):
            for p in future.result():
                if writer is not None:
                    writer.append(spec, p)
                done[p["point"]] = p
            if progress is not None:
                progress(len(done), count)
    except BaseException:
        # Stopped (Ctrl-C, a failed task, a progress callback that raised): the cluster need not
        # go on with points nobody will collect; the journal keeps what arrived.
        client.cancel(futures)
        raise
    return {"name": spec.name, "parameters": list(spec.keys), "points": [done[i] for i in range(count)],
            "resumed": resumed, "wall_time_s": time.monotonic() - start}
