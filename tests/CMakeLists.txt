# Script tests: htloops on the shared meshes, judged by the independent referee.
set(HTLOOPS_SHARED ${CMAKE_SOURCE_DIR}/../shared)
set(REFEREE_MESHES
  good/igltests__TinyTorus.obj good/cfwen__eight.off good/avax__Kitten.off
  good/trimesh__1002_tray_bottom.STL good/trimesh__fixed_top.ply good/igltut__fertility.off
  good/vhacd__casting.off good/cgal551__knot2.off good/cgal551__cheese.off
  good/cgal551__turbine.off good/c3dtm__rocker-arm.obj good/oded__skull.obj
  tricky/cgal551__double-torus-example.off tricky/gamer__complex-myocardial-surfacemesh.off)
foreach(mesh ${REFEREE_MESHES})
  get_filename_component(stem ${mesh} NAME)
  add_test(NAME referee.${stem}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/${mesh} ${CMAKE_BINARY_DIR}/referee-out)
endforeach()
add_test(NAME referee.synthetic
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/synthetic_referee.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/synthetic-out)
add_test(NAME dls.synthetic
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/dls_referee.sh $<TARGET_FILE:htloops>
                 ${CMAKE_BINARY_DIR}/dls-synthetic-out)
# The DLS engine's loops on the shared meshes it answers (cheese: refused, see design.md;
# the two derived 1M-face meshes: too slow for a test).
set(REFEREE_DLS_MESHES
  good/igltests__TinyTorus.obj good/cfwen__eight.off good/avax__Kitten.off
  good/trimesh__1002_tray_bottom.STL good/trimesh__fixed_top.ply good/igltut__fertility.off
  good/vhacd__casting.off good/cgal551__knot2.off good/cgal551__turbine.off
  good/c3dtm__rocker-arm.obj good/oded__skull.obj tricky/cgal551__double-torus-example.off)
foreach(mesh ${REFEREE_DLS_MESHES})
  get_filename_component(stem ${mesh} NAME)
  add_test(NAME referee_dls.${stem}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/referee_dls.sh $<TARGET_FILE:htloops>
                   ${HTLOOPS_SHARED}/data/${mesh} ${CMAKE_BINARY_DIR}/referee-dls-out)
endforeach()
