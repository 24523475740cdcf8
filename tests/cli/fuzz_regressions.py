#!/usr/bin/python3
"""Runs the inputs the fuzzer (tools/fuzz.py) found bugs with, each a folder of
tests/cli/fuzz_regressions/ holding its files and case.json:

  {"args": ["loops", "{dir}/in.mha", "--iso", "100", "-q", "--json", "{dir}/out.json"],
   "exit": 4, "stderr": "CompressedDataSize",
   "fifo": ["input.off"], "device": [["zero.off", 1, 5]], "found": "..."}

{dir} is a fresh copy of the folder; "fifo" and "device" name special files made there
first (a device node needs root: the case is skipped without). Each case must exit with
"exit", print exactly one line on stderr, "htloops: ..." containing "stderr", and leave
no output file ("--json"/"-o"/... paths) and no temporary file behind when it fails.

usage: fuzz_regressions.py HTLOOPS
"""
import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fuzz_regressions")
OUTPUT_OPTIONS = ("--json", "--polyline", "--vtp", "--png", "--write-surface", "-o", "--mrk-json")


def main():
    binary = sys.argv[1]
    failures, ran, skipped = [], 0, 0
    for name in sorted(os.listdir(HERE)):
        folder = os.path.join(HERE, name)
        spec_path = os.path.join(folder, "case.json")
        if not os.path.isfile(spec_path):
            continue
        spec = json.load(open(spec_path))
        work = tempfile.mkdtemp(prefix="htloops-regression-")
        try:
            case_dir = os.path.join(work, name)
            shutil.copytree(folder, case_dir)
            for f in spec.get("fifo", []):
                os.mkfifo(os.path.join(case_dir, f))
            if spec.get("device") and os.geteuid() != 0:
                print("skip %s: making a device node needs root" % name)
                skipped += 1
                continue
            for f, major, minor in spec.get("device", []):
                os.mknod(os.path.join(case_dir, f), 0o666 | stat.S_IFCHR, os.makedev(major, minor))
            args = [a.replace("{dir}", case_dir) for a in spec["args"]]
            try:
                r = subprocess.run([binary] + args, capture_output=True, timeout=300)
            except subprocess.TimeoutExpired:
                failures.append("%s: still running after 300 s" % name)
                continue
            ran += 1
            err = r.stderr.decode("utf-8", "replace")
            lines = err.splitlines()
            problems = []
            if r.returncode != spec["exit"]:
                problems.append("exit %d, expected %d" % (r.returncode, spec["exit"]))
            if len(lines) != 1 or not lines[0].startswith("htloops: "):
                problems.append("stderr is not one htloops line: %r" % err[:500])
            elif spec.get("stderr", "") not in lines[0]:
                problems.append("stderr does not say %r: %r" % (spec["stderr"], lines[0]))
            if r.returncode != 0:
                for i, a in enumerate(args[:-1]):
                    if a in OUTPUT_OPTIONS and os.path.lexists(args[i + 1]) and \
                            not os.path.lexists(os.path.join(folder, os.path.basename(args[i + 1]))):
                        problems.append("failed run left output %s" % args[i + 1])
            for f in os.listdir(case_dir):
                if f.startswith(".htloops.") and f.endswith(".tmp"):
                    problems.append("temporary file %s left" % f)
            print("%s %s: exit %d, %s" % ("FAIL" if problems else "ok", name, r.returncode,
                                         lines[-1] if lines else "(no stderr)"))
            failures += ["%s: %s" % (name, p) for p in problems]
        finally:
            shutil.rmtree(work, ignore_errors=True)
    print("%d cases run, %d skipped, %d problems" % (ran, skipped, len(failures)))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
