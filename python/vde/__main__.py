"""python3 -m vde sweep SWEEP.toml [--dask tcp://scheduler:8786] [--out results.csv]

A sweep on a Dask distributed cluster (or, without --dask, on local threads), writing the same
CSV and JSON (byte for byte) as `vde sweep`, and keeping the same journal beside them: stopped
and run again, a sweep runs only the points that are missing. `vde sweep --dask` hands its runs
to this. Each worker needs `import vde` and the sweep's files at the same paths (one machine, or
a shared file system).

Exit status: 0, 1 when a point failed or the run was stopped, 2 for a bad file or argument, an
unreachable scheduler, or no Dask.
"""
import argparse
import pathlib
import signal
import sys
import time

from . import _vde
from .sweeps import sweep


def _error(message):
    print(f"vde: error: {message}", file=sys.stderr)


def _clock(s):
    t = int(s + 0.5)
    return f"{t // 3600}:{t // 60 % 60:02d}:{t % 60:02d}" if t >= 3600 else f"{t // 60}:{t % 60:02d}"


class _Progress:
    """The `vde sweep` status line on stderr: points done, elapsed time and an ETA from the
    points run so far (not those read back from the journal)."""

    def __init__(self, resumed):
        self.start = time.monotonic()
        self.resumed = resumed
        self.live = sys.stderr.isatty()

    def __call__(self, done, total):
        elapsed = time.monotonic() - self.start
        ran = max(1, done - self.resumed)
        filled = done * 20 // total if total else 20
        line = (f"sweep: {done}/{total} points [{'#' * filled}{'.' * (20 - filled)}] {_clock(elapsed)} elapsed, "
                f"ETA {_clock(elapsed / ran * (total - done))}")
        print(("\r" + line + "\033[K") if self.live else line, end="" if self.live else "\n",
              file=sys.stderr, flush=True)


def _resumed_in(spec, journal):
    try:
        return len(_vde.read_sweep_journal(spec, journal))
    except _vde.FileError:
        return 0  # sweep() says why


def _stop_on_sigterm(signum, frame):
    # kill (SIGTERM) stops a sweep as Ctrl-C does: the cluster's tasks are cancelled, the
    # journal keeps what arrived.
    raise KeyboardInterrupt


def _sweep_command(args):
    if args.dask:
        try:
            from dask.distributed import Client
        except ImportError as e:
            _error(f"--dask needs Dask distributed (Debian's python3-distributed) for {sys.executable}: {e}")
            return 2
    if args.jobs < 1:
        _error(f"--jobs must be at least 1, got {args.jobs}")
        return 2
    if args.chunk_size is not None and args.chunk_size < 1:
        _error(f"--chunk-size must be at least 1, got {args.chunk_size}")
        return 2
    try:
        spec = _vde.load_sweep(args.sweep)
    except _vde.FileError as e:
        _error(e)
        return 2
    csv = pathlib.Path(args.out or pathlib.Path(args.sweep).stem + ".csv")
    json = csv.with_suffix(".json")
    journal = pathlib.Path(str(csv) + ".journal")
    if args.fresh and journal.exists():
        journal.unlink()
    signal.signal(signal.SIGTERM, _stop_on_sigterm)
    progress = None
    try:
        if args.dask:
            try:
                client = Client(args.dask, timeout=args.connect_timeout_s)
            except (OSError, TimeoutError) as e:
                _error(f"cannot reach the Dask scheduler at {args.dask}: {e}")
                return 2
            with client:
                workers = len(client.scheduler_info().get("workers", {}))
                progress = None if args.quiet else _Progress(_resumed_in(spec, str(journal)))
                result = sweep(spec, client=client, journal=str(journal), chunk_size=args.chunk_size,
                               progress=progress)
            where = f"the Dask cluster at {args.dask} ({workers} worker{'' if workers == 1 else 's'})"
        else:
            result = sweep(spec, jobs=args.jobs, journal=str(journal))
            where = f"{args.jobs} thread{'' if args.jobs == 1 else 's'}"
    except _vde.FileError as e:
        _error(e)
        return 2
    except KeyboardInterrupt:
        if progress is not None and sys.stderr.isatty():
            print(file=sys.stderr)
        _error(f"sweep stopped; the finished points are kept in {journal}: run the same command to resume")
        return 1
    if args.dask and progress is not None and progress.live:
        print(file=sys.stderr)
    _vde.write_sweep_results(spec, result, str(csv), str(json))
    failed = sum(1 for p in result["points"] if not p["ok"])
    print(f"sweep {spec.name}: {len(result['points'])} points ({result['resumed']} resumed, {failed} failed) "
          f"in {result['wall_time_s']:.2f} s on {where}")
    print(f"results: {csv}, {json} (journal {journal})")
    if failed:
        _error(f"{failed} point(s) failed; their errors are in the results' error column")
        return 1
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m vde", description="VDE from Python")
    sub = ap.add_subparsers(dest="command", required=True)
    sw = sub.add_parser("sweep", help="run a sweep file (docs/sweeps.md)")
    sw.add_argument("sweep", help="sweep file")
    sw.add_argument("--dask", metavar="ADDRESS", help="scheduler address, e.g. tcp://127.0.0.1:8786 (default: local threads)")
    sw.add_argument("--jobs", "-j", type=int, default=1, help="local threads when there is no --dask")
    sw.add_argument("--out", help="results CSV; the JSON goes beside it (default: <sweep file name>.csv here)")
    sw.add_argument("--chunk-size", type=int, help="points per Dask task (default: four tasks per worker)")
    sw.add_argument("--connect-timeout-s", type=float, default=30.0, help="how long to wait for the scheduler, s")
    sw.add_argument("--fresh", action="store_true", help="run every point again instead of resuming from the journal")
    sw.add_argument("--quiet", "-q", action="store_true", help="no progress on stderr")
    args = ap.parse_args(argv)
    if args.command == "sweep":
        return _sweep_command(args)
    return 2


if __name__ == "__main__":
    sys.exit(main())
