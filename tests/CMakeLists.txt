# The tests. Labels: `unit` (GoogleTest of the library, from the repository alone: tests/unit
# with tests/data and examples/), `repository` (the fuzzer's, also from the repository
# alone) and `shared` (everything that reads ../shared: its real meshes and its referee,
# tools/verify_loops.py). `ctest -LE shared` needs nothing but the repository.
include(GoogleTest)
set(HTLOOPS_SHARED ${CMAKE_SOURCE_DIR}/../shared)

# GoogleTest: htloops_unit_tests (tests/unit) knows no ../shared at all; htloops_shared_tests
# (tests/shared: the library on the real files; tests/cli: the command, the API against it).
function(htloops_gtest target label)
  add_executable(${target} ${ARGN})
  target_compile_options(${target} PRIVATE ${HTLOOPS_WARNINGS})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${target} PRIVATE
    HTLOOPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HTLOOPS_BINARY="$<TARGET_FILE:htloops>"
    HTLOOPS_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  target_link_libraries(${target} PRIVATE htloops_lib GTest::gtest_main)
  add_dependencies(${target} htloops)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()
file(GLOB HTLOOPS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*_test.cpp)
htloops_gtest(htloops_unit_tests unit ${HTLOOPS_UNIT_TESTS})
file(GLOB HTLOOPS_SHARED_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/shared/*_test.cpp
                                                  ${CMAKE_SOURCE_DIR}/tests/cli/*_test.cpp)
htloops_gtest(htloops_shared_tests shared ${HTLOOPS_SHARED_TESTS})
target_compile_definitions(htloops_shared_tests PRIVATE HTLOOPS_SHARED_DIR="${HTLOOPS_SHARED}")

# Script tests: htloops on the shared meshes, judged by the independent referee.
set(REFEREE_MESHES
  good/igltests__TinyTorus.obj good/cfwen__eight.off good/avax__Kitten.off
  good/trimesh__1002_tray_bottom.STL good/trimesh__fixed_top.ply good/igltut__fertility.off
  good/vhacd__casting.off good/cgal551__knot2.off good/cgal551__cheese.off
  good/cgal551__turbine.off good/c3dtm__rocker-arm.obj good/oded__skull.obj
  tricky/cgal551__double-torus-example.off tricky/gamer__complex-myocardial-surfacemesh.off)
foreach(mesh ${REFEREE_MESHES})
  get_filename_component(stem ${mesh} NAME)
  add_test(NAME referee.${stem}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/referee.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/${mesh} ${CMAKE_BINARY_DIR}/referee-out)
endforeach()
# The linking engine (no volume complex) on the same meshes and the skull: certified,
# judged by the referee, and each loop classified by the volume method (tests/referee/linking_referee.sh).
foreach(mesh ${REFEREE_MESHES})
  get_filename_component(stem ${mesh} NAME)
  add_test(NAME linking.${stem}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/linking_referee.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/${mesh} ${CMAKE_BINARY_DIR}/linking-out)
endforeach()
# A generated surface of genus 529 (a plate with 23 x 23 square holes), exact lattice
# coordinates and jittered.
add_test(NAME linking.plate_genus529
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/linking_plate.sh $<TARGET_FILE:htloops> 23
                 ${CMAKE_BINARY_DIR}/linking-out)
add_test(NAME linking.plate_genus529_jittered
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/linking_plate.sh $<TARGET_FILE:htloops> 23
                 ${CMAKE_BINARY_DIR}/linking-out 0.02)
# Genus 1,024 (the covering roots of the linking engine at high genus, docs/design.md) and
# a 64^3 gyroid lattice through the iso-surface path.
add_test(NAME linking.plate_genus1024_jittered
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/linking_plate.sh $<TARGET_FILE:htloops> 32
                 ${CMAKE_BINARY_DIR}/linking-out 0.01)
add_test(NAME linking.gyroid_64
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/linking_gyroid.sh $<TARGET_FILE:htloops> 64 3
                 ${CMAKE_BINARY_DIR}/linking-out)
add_test(NAME referee.synthetic
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/synthetic_referee.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/synthetic-out)

# Topology simplification, judged by the referee and by `tetgen -d` (tests/referee/simplify_check.sh):
# every mesh of data/good up to 100k faces (the skull has 100,002), --genus0 and --count 1.
# Cheese (genus 133) may need loops from the surface alone in its last rounds (see
# docs/design.md, "Simplification at scale").
set(SIMPLIFY_MESHES
  igltests__TinyTorus.obj cfwen__eight.off avax__Kitten.off trimesh__1002_tray_bottom.STL
  trimesh__fixed_top.ply igltut__fertility.off vhacd__casting.off cgal551__knot2.off
  cgal551__turbine.off c3dtm__rocker-arm.obj cgal551__cheese.off oded__skull.obj)
foreach(mesh ${SIMPLIFY_MESHES})
  add_test(NAME simplify.${mesh}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/simplify_check.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/good/${mesh} ${CMAKE_BINARY_DIR}/simplify-out both)
endforeach()
# The same with HanTun's loops in every round (the default is the linking engine's).
foreach(mesh cfwen__eight.off trimesh__fixed_top.ply igltut__fertility.off vhacd__casting.off
             cgal551__turbine.off cgal551__cheese.off)
  add_test(NAME simplify_hantun.${mesh}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/simplify_check.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/good/${mesh} ${CMAKE_BINARY_DIR}/simplify-hantun-out both)
  set_tests_properties(simplify_hantun.${mesh} PROPERTIES ENVIRONMENT HTLOOPS_ENGINE=hantun)
endforeach()
# --surface-loops: loops from the surface alone in every round (no TetGen), same checks.
foreach(mesh cfwen__eight.off igltut__fertility.off vhacd__casting.off cgal551__knot2.off
             cgal551__turbine.off)
  add_test(NAME simplify_surface.${mesh}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/simplify_check.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/good/${mesh} ${CMAKE_BINARY_DIR}/simplify-out surface)
endforeach()

# Iso-surfaces of volumes: a small run of the benchmark's volume (slab with 9
# holes and tiny balls, NRRD with a hand-written header) must give the known genera and
# pass the referee; a real MRI from Debian's insighttoolkit5-examples, when installed.
add_test(NAME iso.bench_small
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/bench/iso_bench.py
                 --htloops $<TARGET_FILE:htloops> --n 72 --holes 3 --balls 12 --referee --check
                 --out ${CMAKE_BINARY_DIR}/iso-bench-small)
add_test(NAME iso.real_mri
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/iso_real.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/iso-real-out)
set_tests_properties(iso.real_mri PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME dls.synthetic
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/dls_referee.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/dls-synthetic-out)
# The DLS engine's loops on the shared meshes it answers, except those too slow for a test:
# cheese (answered at sample level 3, bench/RESULTS.md "DLS engine: cheese by sample level")
# and the two derived 1M-face meshes.
set(REFEREE_DLS_MESHES
  good/igltests__TinyTorus.obj good/cfwen__eight.off good/avax__Kitten.off
  good/trimesh__1002_tray_bottom.STL good/trimesh__fixed_top.ply good/igltut__fertility.off
  good/vhacd__casting.off good/cgal551__knot2.off good/cgal551__turbine.off
  good/c3dtm__rocker-arm.obj good/oded__skull.obj tricky/cgal551__double-torus-example.off)
foreach(mesh ${REFEREE_DLS_MESHES})
  get_filename_component(stem ${mesh} NAME)
  add_test(NAME referee_dls.${stem}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/referee_dls.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/${mesh} ${CMAKE_BINARY_DIR}/referee-dls-out)
endforeach()

# The DLS engine's loops do not depend on the heap layout (tests/referee/dls_determinism.sh): tray
# bottom under five malloc layouts, about 2 s.
add_test(NAME dls.determinism
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/dls_determinism.sh $<TARGET_FILE:htloops>
                 ${HTLOOPS_SHARED}/data/good/trimesh__1002_tray_bottom.STL
                 ${CMAKE_BINARY_DIR}/dls-determinism-out)

# The Delaunay path on generated Delaunay surfaces, against the TetGen path and the referee.
add_test(NAME delaunay.generated
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/delaunay_referee.sh $<TARGET_FILE:htloops>
                 $<TARGET_FILE:gen_delaunay_surface> ${CMAKE_BINARY_DIR}/delaunay-out)

# Figure 4 of the DLS paper (tools/gen_knotty_solid.cpp): a box with a knotted tunnel and
# the knotty cup. DLS must refuse (exit 17, one line), HanTun's loops must pass the referee.
add_test(NAME dls.knotty
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/dls_knotty.sh $<TARGET_FILE:htloops>
                 $<TARGET_FILE:gen_knotty_solid> ${CMAKE_BINARY_DIR}/dls-knotty-out)
# Bing's house with two rooms, thickened (tools/gen_knotty_solid.cpp): with a handle DLS must
# refuse (exit 17, one line); the slit house (the control) DLS answers; the referee passes.
add_test(NAME dls.house
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee/dls_house.sh $<TARGET_FILE:htloops>
                 $<TARGET_FILE:gen_knotty_solid> ${CMAKE_BINARY_DIR}/dls-house-out)

# The loops as VTK PolyData (.vtp) and OBJ segments, read back with VTK's own readers
# (Debian's python3-vtk9, as ParaView and 3D Slicer read them); skipped without it.
add_test(NAME vtk.readback
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/vtk_readback.py $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/vtk-readback-out ${HTLOOPS_SHARED}/data/good/cfwen__eight.off
                 ${HTLOOPS_SHARED}/data/good/cgal551__knot2.off)
set_tests_properties(vtk.readback PROPERTIES SKIP_RETURN_CODE 77)

# The library installed and used by a project of its own (find_package(htloops)).
add_test(NAME install.consumer
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${HTLOOPS_SHARED}/data/good/cfwen__eight.off)

# The fuzzer (tools/fuzz.py): 300 seeded mutants of every mesh format, the volume
# headers and the command line (about a minute on 2 cores); any crash, hang, exit 16,
# destroyed file or error that is not one line fails it. bench/fuzz_long.sh runs more.
add_test(NAME fuzz.short
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/fuzz.py --htloops $<TARGET_FILE:htloops>
                 --seed 17 --runs 300 --jobs 2 --timeout 120)
# Every input the fuzzer found a bug with, with its expected exit code and one-line error.
add_test(NAME fuzz.regressions
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/fuzz_regressions.py $<TARGET_FILE:htloops>)
# The loops as 3D Slicer markups (--mrk-json), read back with Python's json and checked
# against Slicer's markups schema v1.0.3 and the report (tests/cli/markups_check.py).
add_test(NAME markups.readback
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/markups_check.py $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/markups-out ${CMAKE_SOURCE_DIR}/examples/eight.off
                 ${HTLOOPS_SHARED}/data/good/cgal551__knot2.off)

# The Python module (-DHTLOOPS_PYTHON=ON): its pytest suite (python/tests: the CLI's reports,
# meshio, the bad files' error kinds, classify/features/simplify/render, the GIL, the Dask
# batch mode) with the interpreter the module was built for; and the README's offline install
# into a fresh venv (reusing this build tree: setup.py re-runs this configuration unchanged
# and finds _htloops up to date; alone, since it re-runs CMake here).
if(HTLOOPS_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${HTLOOPS_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/python/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${HTLOOPS_PYTHONPATH};HTLOOPS_BINARY=$<TARGET_FILE:htloops>;HTLOOPS_SHARED_DIR=${HTLOOPS_SHARED}")
  add_test(NAME python.venv_install
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/python_venv.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/python-venv)
  set_tests_properties(python.venv_install PROPERTIES RUN_SERIAL TRUE)
endif()

# Repair on request (tests/cli/repair_check.sh): each mesh broken six ways (a deleted
# face, a deleted ring of faces, a seam of split vertices in an OBJ, duplicate faces, a
# pinched vertex joining two copies, dust triangles); refused with a hint without --repair;
# with it, the genus and loops of the original and the referee's pass on the repaired surface.
foreach(mesh cfwen__eight.off igltut__fertility.off vhacd__casting.off cgal551__knot2.off)
  add_test(NAME repair.${mesh}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/repair_check.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/good/${mesh} ${CMAKE_BINARY_DIR}/repair-out)
endforeach()

# Bodies that touch at edges, vertices or walls (tests/cli/dirty_solids_check.sh): repaired
# into the bodies they are, each of the genus its construction means, refereed.
add_test(NAME repair.dirty_solids
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/dirty_solids_check.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/dirty-solids-out)

# Repair by voxels (tests/cli/voxel_repair_check.sh): overlapping bodies and a surface among
# loose triangles become the solid they mean, refereed with its intersection check.
add_test(NAME repair.voxel
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/voxel_repair_check.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/voxel-repair-out)

# Every script test above reads ../shared (its meshes or its referee)
get_property(htloops_script_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${htloops_script_tests} PROPERTIES LABELS shared)
# ... except the fuzzer's, which need only the repository.
set_tests_properties(fuzz.short fuzz.regressions PROPERTIES LABELS repository)
