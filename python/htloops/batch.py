"""Handle and tunnel loops of many meshes on a Dask cluster.

    python3 -m htloops.batch INPUTS... -o OUT_DIR [--scheduler ADDRESS] [--workers N]
        [--timeout S] [--memory-limit SIZE] [--threads N] [--retry-failed] [-q]
        [the options of `htloops loops`: --engine E, --repair, --min-genus G, ...]

INPUTS are mesh files, folders (their .off .obj .ply .stl files, in subfolders too) or glob
patterns; one that names nothing is a failed row of the summary, not the end of the batch. One task
per mesh, on a local cluster of N worker processes on this machine (loopback only) or, with
--scheduler, on an existing Dask cluster (`dask-scheduler`, `dask-worker ADDRESS` on other
machines; they need htloops installed and OUT_DIR and the inputs at the same paths).

Each task runs the mesh in a subprocess of its worker (python3 -m htloops._one), so a mesh
that crashes, hangs (killed after --timeout seconds) or runs out of memory (--memory-limit,
the address space of that subprocess; also the local workers' Dask memory limit) is
recorded as failed and never takes a worker or the batch down. The options of `htloops
loops` that decide its result (--engine, --repair and its settings, --min-genus, ...: every
row of the option table that `loops` and htloops.loops_file share; `--help` lists them) mean
what they mean there and go to each mesh; --threads is per mesh (default 1, as the workers
run side by side). Per mesh OUT_DIR gets
NAME.json (the report of `htloops loops MESH --json`) and NAME.status.json (its summary
row); OUT_DIR/summary.csv has one row per input. A second run over the same OUT_DIR skips
the meshes already done (same path, size, modification time, options and htloops version):
ok ones always, failed ones unless --retry-failed. The exit code is 1 when any mesh of the
summary failed, else 0.
"""

import argparse
import csv
import glob
import hashlib
import json
import os
import signal
import subprocess
import sys
import time

MESH_EXTENSIONS = (".off", ".obj", ".ply", ".stl")
COLUMNS = ["file", "vertices", "faces", "components", "genus", "handles", "tunnels",
           "handle_length", "tunnel_length", "engine", "repair", "options", "report", "seconds",
           "peak_memory_mb", "status", "error_kind", "error_message"]
# The options of the batch itself; every other keyword of the options dict is a loops
# keyword (the option table's) and part of what makes a run this run.
BATCH_OPTIONS = ("timeout", "threads", "memory_limit", "runner")


def loops_rows():
    """The option table's rows that `htloops loops` and htloops.loops_file share, but for
    --threads (the batch's own, per mesh) and -q."""
    from htloops import OPTIONS
    return [r for r in OPTIONS if "loops" in r["commands"] and "loops_file" in r["functions"]
            and r["keyword"] != "threads"]


def loops_keywords(options):
    """The loops keywords of a batch's options (those given), in a stable order."""
    return {k: options[k] for k in sorted(options) if k not in BATCH_OPTIONS and options[k] is not None}


def _version():
    try:
        from htloops import __version__
        return __version__
    except ImportError:  # the module is not built: the runner is a test's
        return ""


def find_inputs(inputs):
    """The mesh files INPUTS name, in order, each once (absolute paths; folders with their
    subfolders), and the inputs that name nothing, each with why."""
    found, missing = [], []
    for spec in inputs:
        if os.path.isdir(spec):
            paths = sorted(os.path.join(root, n) for root, _, files in os.walk(spec)
                           for n in files if n.lower().endswith(MESH_EXTENSIONS))
            if not paths:
                missing.append((spec, "a folder without .off .obj .ply .stl files"))
        elif os.path.exists(spec):
            paths = [spec]
        else:
            paths = sorted(glob.glob(spec, recursive=True))
            if not paths:
                missing.append((spec, "no such file, folder or match"))
        found.extend(os.path.abspath(p) for p in paths if os.path.isfile(p))
    return list(dict.fromkeys(found)), missing


def output_names(paths):
    """A name per path for its files in OUT_DIR: the file name, and where two inputs share
    one, the file name with a hash of the path."""
    base = [os.path.basename(p) for p in paths]
    names = []
    for p, b in zip(paths, base):
        if base.count(b) > 1:
            b = f"{b}-{hashlib.sha1(p.encode()).hexdigest()[:8]}"
        names.append(b)
    return names


def _stamp(path, options):
    """What makes a finished run this run: the file, the options that change its result and
    the program."""
    st = os.stat(path)
    return {"size": st.st_size, "mtime_ns": st.st_mtime_ns, "version": _version(),
            "options": loops_keywords(options)}


def _options_text(options):
    """The options as the CLI writes them, e.g. "--engine hantun --repair --threads 1"."""
    words = []
    flags = {r["keyword"]: r for r in loops_rows()}
    for k, v in loops_keywords(options).items():
        row = flags[k]
        if row["type"] == "flag":
            words.append(row["flag"])  # given only to change the default: the flag says it
        else:
            words.append(f"{row['flag']} {'none' if v == float('inf') else v}")
    if options.get("threads"):
        words.append(f"--threads {options['threads']}")
    return " ".join(words)


def row_from_report(path, report):
    """The summary row of a successful run's report (the CLI's format)."""
    comps = report["components"]
    return {"file": path, "vertices": report["mesh"]["vertices"],
            "faces": report["mesh"]["triangles"], "components": len(comps),
            "genus": report["genus"],
            "handles": sum(c["handles"] for c in comps),
            "tunnels": sum(c["tunnels"] for c in comps),
            "handle_length": sum(c["handle_length"] for c in comps),
            "tunnel_length": sum(c["tunnel_length"] for c in comps),
            "engine": report["tool"]["engine"], "status": "ok", "error_kind": "",
            "error_message": ""}


def _write_json(path, data):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
    os.replace(tmp, path)


def _last_line(text):
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[-1] if lines else ""


def run_one(path, out_dir, name, options):
    """The task: the mesh at `path` in a subprocess; writes NAME.json (on success) and
    NAME.status.json; returns the summary row. Never raises for a bad mesh."""
    report_path = os.path.join(out_dir, name + ".json")
    cmd = list(options.get("runner") or [sys.executable, "-m", "htloops._one"])
    cmd += [path, report_path, "--threads", str(options.get("threads", 1)),
            "--options", json.dumps(loops_keywords(options))]
    if options.get("memory_limit"):
        cmd += ["--memory-limit", str(int(options["memory_limit"]))]
    row = {c: "" for c in COLUMNS}
    row.update(file=path, status="failed", options=_options_text(options),
               engine=options.get("engine") or "linking")
    start = time.monotonic()
    # Its own session: a timeout kills TetGen's children too.
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=options.get("timeout"))
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        row.update(seconds=time.monotonic() - start, error_kind="timeout",
                   error_message=f"{path}: no answer within {options['timeout']} s (killed)")
        return _record(out_dir, name, path, row, options)
    row["seconds"] = time.monotonic() - start
    try:
        record = json.loads(_last_line(out))
    except ValueError:
        record = None
    if proc.returncode < 0:
        sig = signal.Signals(-proc.returncode).name
        row.update(error_kind="crash", error_message=f"{path}: the computation died of {sig}")
    elif not isinstance(record, dict):
        row.update(error_kind="internal",
                   error_message=f"{path}: exit code {proc.returncode}: {_last_line(err)}"[:500])
    else:
        row["peak_memory_mb"] = record.get("peak_memory_mb", "")
        if record.get("status") == "ok":
            with open(report_path) as f:
                report = json.load(f)
            row.update(row_from_report(path, report))
            row["report"] = name + ".json"
            row["repair"] = record.get("repair", "")  # what --repair did, or ""
        else:
            row.update(error_kind=record.get("error_kind", "internal"),
                       error_message=record.get("error_message", ""))
    return _record(out_dir, name, path, row, options)


def _record(out_dir, name, path, row, options):
    try:
        row["stamp"] = _stamp(path, options)
    except OSError:
        row["stamp"] = None
    _write_json(os.path.join(out_dir, name + ".status.json"), row)
    return row


def finished_row(out_dir, name, path, retry_failed, options):
    """The row of an earlier run of this very file with these options and this htloops
    (same path, size, mtime, result options, version), if it counts as done: ok with its
    report present, or failed (unless retry_failed)."""
    try:
        with open(os.path.join(out_dir, name + ".status.json")) as f:
            row = json.load(f)
        if row.get("file") != path or row.get("stamp") != _stamp(path, options):
            return None
    except (OSError, ValueError):
        return None
    if row.get("status") == "ok":
        return row if os.path.exists(os.path.join(out_dir, name + ".json")) else None
    return None if retry_failed else row


def _shown_path(path):
    """A path as the summary shows it: relative to the current folder when inside it."""
    rel = os.path.relpath(path)
    return path if rel.startswith(os.pardir) else rel


def _readable(key, value):
    if value is None or value == "":
        return ""
    if key in ("handle_length", "tunnel_length"):
        return f"{float(value):.6g}"
    if key == "seconds":
        return f"{float(value):.2f}"
    if key == "peak_memory_mb":
        return f"{float(value):.1f}"
    if key == "file" and os.path.isabs(str(value)):
        return _shown_path(value)
    return value


def write_summary(out_dir, rows):
    """summary.csv: a row per input; lengths to 6 significant digits (the reports have them
    all), seconds to 0.01, memory to 0.1 MB; files relative to the current folder when
    inside it, reports relative to OUT_DIR."""
    path = os.path.join(out_dir, "summary.csv")
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for row in rows:
            w.writerow({k: _readable(k, row.get(k, "")) for k in COLUMNS})
    os.replace(tmp, path)
    return path


class Progress:
    """A one-line progress bar on stderr (a line per mesh when stderr is not a terminal)."""

    def __init__(self, total, done, skipped, failed, quiet):
        # done and failed start with the rows known already (skipped and missing inputs),
        # so that the bar's counts end as the summary's.
        self.total, self.done, self.skipped, self.failed = total, done, skipped, failed
        self.quiet = quiet
        self.tty = sys.stderr.isatty()
        self.show("")

    def update(self, row):
        self.done += 1
        failed = row["status"] != "ok"
        self.failed += failed
        if failed and self.tty and not self.quiet:  # a failure keeps its own line
            sys.stderr.write(f"\r\033[Khtloops.batch: {row['error_message'] or row['file']}\n")
        self.show(os.path.basename(row["file"]) + (" failed: " + row["error_kind"]
                                                  if failed else " ok"))

    def show(self, last):
        if self.quiet:
            return
        width = 30
        filled = width * self.done // max(self.total, 1)
        line = (f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} meshes"
                f" ({self.skipped} skipped, {self.failed} failed) {last}")
        if self.tty:
            sys.stderr.write("\r\033[K" + line)
            if self.done == self.total:
                sys.stderr.write("\n")
        else:
            sys.stderr.write(line + "\n")
        sys.stderr.flush()


def _client(args):
    from distributed import Client, LocalCluster
    if args.scheduler:
        client = Client(args.scheduler)
        if not client.scheduler_info()["workers"]:
            print(f"htloops.batch: waiting for a worker at {args.scheduler} "
                  f"(dask-worker {args.scheduler})", file=sys.stderr)
        return client, None
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address=None,
                           memory_limit=args.memory_limit or "auto", silence_logs=40)
    return Client(cluster), cluster


def run(args):
    try:
        from dask.utils import parse_bytes
        from distributed import as_completed
    except ImportError as e:
        raise SystemExit(f"htloops.batch needs Dask's distributed ({e}; Debian: apt-get install "
                         "python3-distributed)")

    paths, missing = find_inputs(args.inputs)
    names = output_names(paths)
    os.makedirs(args.out, exist_ok=True)
    out_dir = os.path.abspath(args.out)
    memory = parse_bytes(args.memory_limit) if args.memory_limit else 0
    if not memory and not args.scheduler:  # the local workers' share of this machine
        memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // args.workers
    options = {"timeout": args.timeout, "threads": args.threads, "memory_limit": memory,
               "runner": args.runner.split() if args.runner else None}
    options.update({r["keyword"]: getattr(args, r["keyword"]) for r in loops_rows()})
    rows = {}
    todo = []
    for path, name in zip(paths, names):
        row = finished_row(out_dir, name, path, args.retry_failed, options)
        if row is not None:
            rows[path] = row
        else:
            todo.append((path, name))
    skipped = len(rows)
    for spec, why in missing:  # a row each, after the meshes
        row = {c: "" for c in COLUMNS}
        row.update(file=spec, status="failed", error_kind="unreadable",
                   error_message=f"{spec}: {why}", options=_options_text(options))
        rows[spec] = row
        paths.append(spec)
    progress = Progress(len(paths), len(rows), skipped,
                        sum(r["status"] != "ok" for r in rows.values()), args.quiet)
    if todo:
        client, cluster = _client(args)
        try:
            futures = {client.submit(run_one, path, out_dir, name, options, pure=False,
                                     key=f"htloops-{name}-{time.time_ns()}"): path
                       for path, name in todo}
            for future in as_completed(futures):
                path = futures[future]
                try:
                    row = future.result()
                except Exception as e:  # the worker died (KilledWorker) or the task failed
                    row = {c: "" for c in COLUMNS}
                    row.update(file=path, status="failed", error_kind="worker",
                               error_message=f"{path}: {type(e).__name__}: {e}"[:500])
                rows[path] = row
                progress.update(row)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    summary = write_summary(out_dir, [rows[p] for p in paths])
    failed = sum(rows[p]["status"] != "ok" for p in paths)
    if not args.quiet:
        print(f"{summary}: {len(paths)} meshes, {len(paths) - failed} ok, {failed} failed, "
              f"{skipped} skipped (done before)")
    return 1 if failed else 0


def _seconds_or_none(text):
    """--timeout: seconds (more than 0) or the word none (no limit), as the CLI's
    --tetgen-timeout; None stands for none."""
    if text == "none":
        return None
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of seconds or none")
    if not (x > 0 and x != float("inf")):
        raise argparse.ArgumentTypeError(f"{text} is not more than 0 (leave it out: 3600 s; none: no limit)")
    return x


def _value_of(row):
    """The argparse type of a row's value: as the CLI reads it (none: no limit)."""
    def read(text):
        if row["type"] == "integer":
            return int(text)
        if text == "none" and "none" in row["values"]:
            return float("inf")
        return float(text)
    read.__name__ = row["type"]  # argparse names it in "invalid integer value"
    return read


def add_loops_arguments(group):
    """The options of `htloops loops` (loops_rows) as arguments, from the option table: the
    same flags, values and help; each left out (None) unless given, so that the library's
    default holds."""
    for row in loops_rows():
        default = f" (default {row['cli_default']})" if row["cli_default"] else ""
        kw = dict(dest=row["keyword"], default=None, help=row["cli_help"].replace("%", "%%") + default)
        if row["type"] == "flag":
            group.add_argument(row["flag"], action="store_false" if row["negated"] else "store_true", **kw)
        elif row["type"] == "choice":
            group.add_argument(row["flag"], choices=row["values"].split("|"), **kw)
        else:
            group.add_argument(row["flag"], type=_value_of(row), metavar=row["type"].upper(), **kw)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m htloops.batch",
                                description="handle and tunnel loops of many meshes on Dask")
    p.add_argument("inputs", nargs="+", metavar="INPUT", help="mesh files, folders or globs")
    p.add_argument("-o", "--out", required=True, metavar="OUT_DIR")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="an existing Dask scheduler (tcp://host:8786); default a local cluster")
    p.add_argument("--workers", type=int, default=2, help="local cluster: worker processes (2)")
    p.add_argument("--timeout", type=_seconds_or_none, default=3600.0,
                   help="seconds per mesh before it is killed (3600), or none")
    p.add_argument("--memory-limit", metavar="SIZE",
                   help="memory per mesh (its subprocess's address space) and per local worker, "
                        "e.g. 4GB (default: this machine's memory / workers)")
    p.add_argument("--threads", type=int, default=1, help="threads per mesh (1)")
    p.add_argument("--retry-failed", action="store_true",
                   help="run meshes that failed in an earlier run again (ok ones are skipped)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress on stderr")
    p.add_argument("--runner", help=argparse.SUPPRESS)  # tests: the command run per mesh
    add_loops_arguments(p.add_argument_group("the options of `htloops loops`, per mesh"))
    args = p.parse_args(argv)
    if args.workers < 1:
        p.error("--workers must be at least 1")
    if args.threads < 1:
        p.error("--threads must be at least 1")
    # The loops options as each mesh will take them: a value out of range is one usage
    # error now, in the CLI's words, not a failed row per mesh.
    import htloops
    given = {r["keyword"]: getattr(args, r["keyword"]) for r in loops_rows()}
    try:
        htloops._lib.check_loops_file_options(
            dict({k: v for k, v in given.items() if v is not None}, messages="cli"))
    except htloops.Error as e:
        p.error(str(e).replace("loops_file(): ", ""))
    return run(args)


if __name__ == "__main__":
    # Through the package, so that the workers unpickle htloops.batch.run_one, not __main__'s.
    from htloops.batch import main as _main
    sys.exit(_main())
