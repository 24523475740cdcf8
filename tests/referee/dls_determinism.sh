#!/usr/bin/env bash
# The DLS engine's loops must be a function of the input alone, not of the heap layout.
# CGAL's finite_edges iterator reports each Delaunay edge at its incident cell of smallest
# address, and the facets' numbering (which breaks ties in the collapse) followed it: about
# 1 run in 10 of tray_bottom gave other loops (docs/design.md, DLS, "Determinism"). Here
# the same mesh is run under different heap layouts: the default (huge-page heap), the
# plain heap, and the cells' blocks from mmap (mmap_threshold: blocks at falling
# addresses, the opposite of their order in CGAL's container); every run's loops must be
# those of the first run, byte for byte.
# usage: dls_determinism.sh HTLOOPS MESH OUT_DIR
set -uo pipefail
htloops=$1 mesh=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
run() {  # run NAME [ENV...]: writes $out/NAME.json
  local name=$1; shift
  env "$@" "$htloops" loops "$mesh" --engine dls -q --json "$out/$name.json" > /dev/null 2> "$out/$name.err" ||
    { echo "FAIL $name: exit $? $(cat "$out/$name.err")"; exit 1; }
}
run default
run plain HTLOOPS_NO_HUGE_PAGES=1
run mmap4k HTLOOPS_NO_HUGE_PAGES=1 GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4096
run mmap16k HTLOOPS_NO_HUGE_PAGES=1 GLIBC_TUNABLES=glibc.malloc.mmap_threshold=16384
run huge_mmap8k GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=8192
/usr/bin/python3 - "$out" default plain mmap4k mmap16k huge_mmap8k <<'PY'
import json, sys
out, first, *rest = sys.argv[1:]
def loops(name):
    return json.load(open(f"{out}/{name}.json"))["loops"]
ref = loops(first)
fail = not ref
for name in rest:
    got = loops(name)
    same = sum(a == b for a, b in zip(ref, got))
    ok = len(got) == len(ref) and same == len(ref)
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {same} of {len(ref)} loops as in the {first} run"
          + ("" if len(got) == len(ref) else f" ({len(got)} loops)"))
    fail |= not ok
sys.exit(1 if fail else 0)
PY
