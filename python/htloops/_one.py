"""One mesh of a batch, in a process of its own (htloops.batch runs it per mesh):

    python3 -m htloops._one MESH OUT.json [--options JSON] [--threads N] [--memory-limit BYTES]

--options: htloops.loops_file's keywords as a JSON object ({"engine": "hantun", "repair":
true}); messages name options as the CLI does (the batch offers its flags). Writes the report
of `htloops loops MESH --json` to OUT.json (atomically) and prints one
line of JSON on stdout: {"status": "ok", "seconds"} or {"status": "failed", "error_kind",
"error_message", "exit_code"}, with "peak_memory_mb". The exit code is the CLI's (0, or
the error kind's). --memory-limit caps the address space of this process and its TetGen
children (RLIMIT_AS) once htloops is imported; running out is the error kind "memory".
"""

import argparse
import json
import os
import resource
import sys
import time


def _peak_mb():
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, children) / 1024.0


def _write_atomically(path, text):
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def _finish(record, code):
    record["peak_memory_mb"] = _peak_mb()
    print(json.dumps(record), flush=True)
    sys.exit(code)


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m htloops._one")
    p.add_argument("mesh")
    p.add_argument("out")
    p.add_argument("--options", default="{}", help="loops_file's keywords, as JSON")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--memory-limit", type=int, default=0, help="bytes of address space (0: none)")
    a = p.parse_args(argv)

    import htloops  # before the limit: the interpreter and numpy are not the mesh's cost

    start = time.monotonic()
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    if a.memory_limit > 0:
        limit = a.memory_limit if hard == resource.RLIM_INFINITY else min(a.memory_limit, hard)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    options = dict(json.loads(a.options), threads=a.threads, messages="cli")
    try:
        result = htloops.loops_file(a.mesh, **options)
        text = json.dumps(result["report"], indent=1) + "\n"
        # What --repair did, as the CLI's warning line says it (its counts in their order).
        prefix = f"repair: {a.mesh}: "
        repaired = [w[len(prefix):] for w in result["warnings"] if w.startswith(prefix)]
    except MemoryError:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))  # room to report it
        _finish({"status": "failed", "error_kind": "memory",
                 "error_message": f"{a.mesh}: out of memory (limit {a.memory_limit} bytes)",
                 "exit_code": 1}, 1)
    except htloops.Error as e:
        _finish({"status": "failed", "error_kind": e.kind, "error_message": str(e),
                 "exit_code": e.exit_code}, e.exit_code)
    resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    _write_atomically(a.out, text)
    _finish({"status": "ok", "seconds": time.monotonic() - start,
             "repair": repaired[0] if repaired else ""}, 0)


if __name__ == "__main__":
    main()
