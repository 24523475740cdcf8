#!/usr/bin/env bash
# Installs the build BUILD_DIR into a scratch prefix (public headers only, each compiling
# alone), builds tests/cli/consumer against it with
# find_package(htloops), and checks what it prints for a genus-2 mesh; also that the
# consumer needs none of ITK, EGL/OpenGL, PNG (it links htloops::htloops alone) and that a
# version the installed copy does not have is refused.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR MESH
set -euo pipefail
build=$1 src=$2 mesh=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/htloops/htloops.hpp"
test -f "$work/prefix/lib/cmake/htloops/htloopsConfig.cmake"
test -f "$work/prefix/lib/cmake/htloops/htloopsConfigVersion.cmake"
test -x "$work/prefix/bin/htloops"
# Only the public headers (the facade and what it includes): no engine internals.
for internal in algorithms/simplify_internal.hpp dls/core_graph_internal.hpp linking/linking_form.hpp \
                topology/z2.hpp; do
  if [[ -e "$work/prefix/include/htloops/$internal" ]]; then echo "installed: $internal"; exit 1; fi
done
# Every installed header compiles on its own, from the prefix alone.
for header in $(cd "$work/prefix/include" && find htloops -name '*.hpp'); do
  echo "#include <$header>" | g++ -std=c++20 -fsyntax-only -x c++ -I"$work/prefix/include" - ||
    { echo "installed $header does not compile alone"; exit 1; }
done
cmake -S "$src/tests/cli/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }
link=$(cat "$work/build/CMakeFiles/consumer.dir/link.txt")
for lib in ITK itk EGL OpenGL png; do
  if grep -q -- "$lib" <<<"$link"; then echo "the consumer links $lib: $link"; exit 1; fi
done
out=$("$work/build/consumer" "$mesh")
echo "$out"
version=$("$work/prefix/bin/htloops" --version | awk '{print $NF}')
[[ "$out" == "version $version genus 2 loops 4 handles 2 tunnels 2" ]] || { echo "unexpected: $out"; exit 1; }
# The installed command's loops are the consumer's.
"$work/prefix/bin/htloops" loops -q "$mesh" --json "$work/r.json" >/dev/null
grep -q '"genus": 2' "$work/r.json" || { echo "installed htloops: no genus 2"; exit 1; }
# A newer minor version than installed is refused by the version file.
mkdir -p "$work/newer" && cp "$src/tests/cli/consumer/main.cpp" "$work/newer/"
sed 's/find_package(htloops 0.1 REQUIRED)/find_package(htloops 99.0 REQUIRED)/' \
    "$src/tests/cli/consumer/CMakeLists.txt" >"$work/newer/CMakeLists.txt"
if cmake -S "$work/newer" -B "$work/newer/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null 2>&1; then
  echo "find_package(htloops 99.0) was accepted"; exit 1
fi
echo "consumer: OK"
