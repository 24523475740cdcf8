#!/usr/bin/env bash
# The README's install of the Python module, offline: a fresh venv with Debian's site
# packages, `pip install --no-build-isolation` of the repository (pip may not reach any
# index: PIP_NO_INDEX), then import it there and compute. Reuses the build tree given
# (HTLOOPS_BUILD_DIR) so that the module is not compiled a second time.
#   tests/cli/python_venv.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
/usr/bin/python3 -m venv --system-site-packages "$out/venv"
HTLOOPS_BUILD_DIR="$build" PIP_NO_INDEX=1 "$out/venv/bin/pip" install -q --no-build-isolation "$src"
cd "$out"
venv/bin/python - "$src" <<'PY'
import sys
import htloops
assert htloops.__file__.startswith(sys.prefix), htloops.__file__  # the venv's copy
V, F = htloops.read_mesh(sys.argv[1] + "/examples/eight.off")
r = htloops.loops(V, F)
assert r["genus"] == 2 and len(r["loops"]) == 4, r["genus"]
# The type stubs are installed beside the package (PEP 561), and the signatures are real.
import inspect, pathlib
package = pathlib.Path(htloops.__file__).parent
assert (package / "py.typed").exists() and (package / "__init__.pyi").exists(), list(package.iterdir())
assert "repair" in inspect.signature(htloops.loops).parameters
print("htloops", htloops.__version__, "from", htloops.__file__, ": genus", r["genus"])
PY
venv/bin/python -m htloops.batch --help >/dev/null

# A Python that cannot build it (here a venv without Debian's site packages: no numpy, as a
# pyenv Python has none) is told in one line what to run instead, before anything builds.
/usr/bin/python3 -m venv "$out/bare"
if PIP_NO_INDEX=1 "$out/bare/bin/pip" install --no-build-isolation "$src" >"$out/bare.log" 2>&1; then
  echo "FAIL: pip install into a venv without numpy succeeded"; exit 1
fi
grep -q "htloops: .* has no numpy; install with Debian's Python instead: /usr/bin/python3 -m venv" "$out/bare.log" ||
  { echo "FAIL: no one-line hint:"; cat "$out/bare.log"; exit 1; }
