cmake_minimum_required(VERSION 3.20)
project(htloops VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HTLOOPS_WERROR "Treat warnings as errors" ON)
option(HTLOOPS_BUILD_TESTS "Build the tests" ON)
option(HTLOOPS_BUILD_CLI "Build the htloops command (needs the volumes and render components)" ON)
# The core library (htloops::htloops: meshes, both papers' engines, the linking engine,
# classify, features, simplify) needs CGAL and TetGen only. The components:
option(HTLOOPS_WITH_DLS "The DLS engine (core graphs, linking numbers) inside the core library" ON)
option(HTLOOPS_WITH_VOLUMES "htloops::volumes: scalar volume files (NRRD, MetaImage, NIfTI, VTK) through ITK" ON)
option(HTLOOPS_WITH_RENDER "htloops::render: pictures (OpenGL through EGL, PNG) and the HTML viewer" ON)
option(HTLOOPS_WITH_OPENVDB "Repair by voxels (--repair-method voxel) through OpenVDB, in the core library" ON)
option(HTLOOPS_PYTHON "The Python module htloops._htloops (pybind11; python/, README \"Python\")" OFF)
if(HTLOOPS_BUILD_CLI AND NOT (HTLOOPS_WITH_VOLUMES AND HTLOOPS_WITH_RENDER AND HTLOOPS_WITH_DLS))
  message(FATAL_ERROR "the htloops command needs HTLOOPS_WITH_VOLUMES, HTLOOPS_WITH_RENDER and "
                      "HTLOOPS_WITH_DLS; for the library alone set HTLOOPS_BUILD_CLI=OFF "
                      "(and HTLOOPS_BUILD_TESTS=OFF)")
endif()
if(HTLOOPS_BUILD_TESTS AND NOT HTLOOPS_BUILD_CLI)
  message(FATAL_ERROR "the tests run the htloops command: set HTLOOPS_BUILD_TESTS=OFF too")
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
# Exact self-intersection tests (src/htloops/mesh/self_intersections.cpp), exact numbers of
# the linking engine and the DLS engine (src/htloops/dls: 3D Delaunay, AABB trees, exact
# predicates). Header-only (with GMP).
find_package(CGAL REQUIRED)
# Hole filling with fairing (src/htloops/mesh/repair.cpp) solves a sparse system with Eigen
# (header-only).
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)

set(HTLOOPS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(HTLOOPS_WERROR)
  list(APPEND HTLOOPS_WARNINGS -Werror)
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HTLOOPS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/htloops)

# Sources by component: render/ and io/scalar_volume.cpp are components of their own, dls/ is in
# the core when HTLOOPS_WITH_DLS.
file(GLOB_RECURSE HTLOOPS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/htloops/*.cpp)
file(GLOB HTLOOPS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/htloops/render/*.cpp)
set(HTLOOPS_VOLUME_SOURCES ${CMAKE_SOURCE_DIR}/src/htloops/io/scalar_volume.cpp)
file(GLOB HTLOOPS_DLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/htloops/dls/*.cpp)
list(REMOVE_ITEM HTLOOPS_CORE_SOURCES ${HTLOOPS_RENDER_SOURCES} ${HTLOOPS_VOLUME_SOURCES})
if(NOT HTLOOPS_WITH_DLS)
  list(REMOVE_ITEM HTLOOPS_CORE_SOURCES ${HTLOOPS_DLS_SOURCES})
endif()

# The version of project() above, for htloops::version(), `htloops --version` and the
# reports' "tool" object.
configure_file(${CMAKE_SOURCE_DIR}/src/htloops/report/version.hpp.in
               ${CMAKE_BINARY_DIR}/generated/htloops/report/version.hpp @ONLY)

# Every library: position-independent (the Python module links them into a shared object).
function(htloops_library target export_name)
  add_library(${target} ${ARGN})
  add_library(htloops::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE ${HTLOOPS_WARNINGS})
  target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

htloops_library(htloops_core htloops ${HTLOOPS_CORE_SOURCES})
set_target_properties(htloops_core PROPERTIES OUTPUT_NAME htloops VERSION ${PROJECT_VERSION})
# tetgen.h is a third-party header: include it as a system header so its warnings stay out.
target_include_directories(htloops_core SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_include_directories(htloops_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(htloops_core PRIVATE TETLIBRARY $<$<BOOL:${HTLOOPS_WITH_DLS}>:HTLOOPS_WITH_DLS>)
target_link_libraries(htloops_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE ${TETGEN_LIBRARY} CGAL::CGAL CGAL::Eigen3_support)
if(HTLOOPS_WITH_OPENVDB)
  # Debian's libopenvdb-dev has FindOpenVDB.cmake in its own folder (with Boost iostreams).
  find_path(HTLOOPS_OPENVDB_MODULE_DIR FindOpenVDB.cmake
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB)
  list(APPEND CMAKE_MODULE_PATH ${HTLOOPS_OPENVDB_MODULE_DIR})
  # FindOpenVDB sets BUILD_SHARED_LIBS ON for its Boost: keep ours.
  set(htloops_shared_libs "${BUILD_SHARED_LIBS}")
  find_package(OpenVDB REQUIRED)
  set(BUILD_SHARED_LIBS "${htloops_shared_libs}")
  target_link_libraries(htloops_core PRIVATE OpenVDB::openvdb)
  target_compile_definitions(htloops_core PRIVATE HTLOOPS_WITH_OPENVDB)
endif()
set(HTLOOPS_INSTALLED_TARGETS htloops_core)

if(HTLOOPS_WITH_VOLUMES)
  # NIfTI headers are checked before ITK reads them (src/htloops/io/scalar_volume.cpp), .nii.gz too.
  find_package(ZLIB REQUIRED)
  # ITK's config looks for HDF5, whose CMake module needs the C compiler.
  enable_language(C)
  find_package(ITK 5 REQUIRED COMPONENTS ITKIOImageBase ITKIONRRD ITKIOMeta ITKIONIFTI ITKIOVTK)
  htloops_library(htloops_volumes volumes ${HTLOOPS_VOLUME_SOURCES})
  set_target_properties(htloops_volumes PROPERTIES OUTPUT_NAME htloops_volumes VERSION ${PROJECT_VERSION})
  target_include_directories(htloops_volumes SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
  target_link_libraries(htloops_volumes PUBLIC htloops_core PRIVATE ZLIB::ZLIB ${ITK_LIBRARIES})
endif()

if(HTLOOPS_WITH_RENDER)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(PNG REQUIRED)
  htloops_library(htloops_render render ${HTLOOPS_RENDER_SOURCES})
  set_target_properties(htloops_render PROPERTIES OUTPUT_NAME htloops_render VERSION ${PROJECT_VERSION})
  target_link_libraries(htloops_render PUBLIC htloops_core PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG)
  # The viewer script (built by viewer/build.mjs, committed) is embedded into the binary.
  set(HTLOOPS_VIEWER_JS ${CMAKE_SOURCE_DIR}/viewer/dist/viewer.js)
  set(HTLOOPS_VIEWER_INC ${CMAKE_BINARY_DIR}/generated/htloops/viewer_bundle.inc)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated/htloops)
  add_custom_command(OUTPUT ${HTLOOPS_VIEWER_INC}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${HTLOOPS_VIEWER_JS} -DOUTPUT=${HTLOOPS_VIEWER_INC}
            -DNAME=kViewerJs -P ${CMAKE_SOURCE_DIR}/viewer/embed.cmake
    DEPENDS ${HTLOOPS_VIEWER_JS} ${CMAKE_SOURCE_DIR}/viewer/embed.cmake
    COMMENT "Embedding viewer/dist/viewer.js")
  target_sources(htloops_render PRIVATE ${HTLOOPS_VIEWER_INC})
  target_include_directories(htloops_render PRIVATE ${CMAKE_BINARY_DIR}/generated)
endif()

# Everything the command and the tests use.
add_library(htloops_lib INTERFACE)
target_link_libraries(htloops_lib INTERFACE htloops_core $<TARGET_NAME_IF_EXISTS:htloops_volumes>
                      $<TARGET_NAME_IF_EXISTS:htloops_render>)

# Install: headers, the libraries, and a package config with version, so that
#   find_package(htloops 0.1 [COMPONENTS volumes render])
#   target_link_libraries(app PRIVATE htloops::htloops [htloops::volumes htloops::render])
# work (tests/consumer/ is such a project, built against an installed copy by a test).
# The public headers: the facade (htloops/htloops.hpp) and the render component's, with
# every header they include, transitively; the rest (the engines' insides, *_internal.hpp,
# the CLI's) stays in the source tree.
function(htloops_public_headers out)
  set(todo ${ARGN})
  set(done "")
  while(todo)
    list(POP_FRONT todo header)
    if(header IN_LIST done)
      continue()
    endif()
    list(APPEND done ${header})
    file(STRINGS ${CMAKE_SOURCE_DIR}/src/${header} includes REGEX "^#include \"htloops/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
      if(EXISTS ${CMAKE_SOURCE_DIR}/src/${included})
        list(APPEND todo ${included})
      endif()
    endforeach()
  endwhile()
  set(${out} ${done} PARENT_SCOPE)
endfunction()
set(HTLOOPS_PUBLIC_ROOTS htloops/htloops.hpp)
if(HTLOOPS_WITH_RENDER)
  list(APPEND HTLOOPS_PUBLIC_ROOTS htloops/render/render_image.hpp htloops/render/viewer_html.hpp)
endif()
htloops_public_headers(HTLOOPS_PUBLIC_HEADERS ${HTLOOPS_PUBLIC_ROOTS})
foreach(header ${HTLOOPS_PUBLIC_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${CMAKE_SOURCE_DIR}/src/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${folder})
endforeach()
install(TARGETS htloops_core EXPORT htloops-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT htloops-targets NAMESPACE htloops:: DESTINATION ${HTLOOPS_CMAKE_DIR})
set(HTLOOPS_COMPONENTS "")
foreach(component volumes render)
  if(TARGET htloops_${component})
    install(TARGETS htloops_${component} EXPORT htloops-${component}-targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(EXPORT htloops-${component}-targets NAMESPACE htloops:: DESTINATION ${HTLOOPS_CMAKE_DIR})
    list(APPEND HTLOOPS_COMPONENTS ${component})
  endif()
endforeach()
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/htloopsConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/htloopsConfig.cmake INSTALL_DESTINATION ${HTLOOPS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/htloopsConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/htloopsConfig.cmake ${CMAKE_BINARY_DIR}/htloopsConfigVersion.cmake
        DESTINATION ${HTLOOPS_CMAKE_DIR})
install(FILES ${CMAKE_SOURCE_DIR}/LICENSE ${CMAKE_SOURCE_DIR}/NOTICE.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Python module (needs the core, and htloops::render for render()); its tests are
# added with the others (tests/CMakeLists.txt).
if(HTLOOPS_PYTHON)
  add_subdirectory(python)
endif()

if(NOT HTLOOPS_BUILD_CLI)
  return()
endif()
find_package(CLI11 REQUIRED)
file(GLOB HTLOOPS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(htloops ${HTLOOPS_CLI_SOURCES})
target_include_directories(htloops PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(htloops PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(htloops PRIVATE htloops_lib CLI11::CLI11)
install(TARGETS htloops RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(HTLOOPS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Delaunay surfaces of known genus for the Delaunay path's tests and benchmark.
add_executable(gen_delaunay_surface tools/gen_delaunay_surface.cpp)
target_compile_options(gen_delaunay_surface PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(gen_delaunay_surface PRIVATE htloops_lib CGAL::CGAL)
# The DLS generation stage alone on cached knots (docs/design.md, Linking numbers).
add_executable(dls_generation_bench tools/dls_generation_bench.cpp)
target_compile_options(dls_generation_bench PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(dls_generation_bench PRIVATE htloops_lib)
# Figure 4 of the DLS paper: a box with a knotted tunnel, and the knotty cup (issue 5).
add_executable(gen_knotty_solid tools/gen_knotty_solid.cpp)
target_compile_options(gen_knotty_solid PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(gen_knotty_solid PRIVATE htloops_lib)
