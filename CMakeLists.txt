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

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
# Pictures (src/htloops/render): OpenGL through EGL without a display (Mesa), PNG files.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
# NIfTI headers are checked before ITK reads them (src/htloops/io/volume.cpp), .nii.gz too.
find_package(ZLIB REQUIRED)
# Exact self-intersection tests (src/htloops/mesh/self_intersections.cpp) and the DLS
# engine (src/htloops/dls: 3D Delaunay, AABB trees, exact predicates). Header-only.
find_package(CGAL REQUIRED)
# Scalar volumes (src/htloops/io/volume.cpp): ITK's image readers and writers. ITK's
# config looks for HDF5, whose CMake module needs the C compiler.
enable_language(C)
find_package(ITK 5 REQUIRED COMPONENTS ITKIOImageBase ITKIONRRD ITKIOMeta ITKIONIFTI ITKIOVTK)

set(HTLOOPS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(HTLOOPS_WERROR)
  list(APPEND HTLOOPS_WARNINGS -Werror)
endif()

file(GLOB_RECURSE HTLOOPS_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/htloops/*.cpp)
add_library(htloops_lib STATIC ${HTLOOPS_LIB_SOURCES})
target_include_directories(htloops_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
# tetgen.h is a third-party header: include it as a system header so its warnings stay out.
target_include_directories(htloops_lib SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_include_directories(htloops_lib SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_compile_definitions(htloops_lib PRIVATE TETLIBRARY HTLOOPS_WITH_DLS)
target_compile_options(htloops_lib PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(htloops_lib PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE ${TETGEN_LIBRARY} OpenGL::OpenGL OpenGL::EGL PNG::PNG ZLIB::ZLIB CGAL::CGAL ${ITK_LIBRARIES})
# The viewer script (built by viewer/build.mjs, committed) is embedded into the binary.
set(HTLOOPS_VIEWER_JS ${CMAKE_SOURCE_DIR}/viewer/dist/viewer.js)
set(HTLOOPS_VIEWER_INC ${CMAKE_BINARY_DIR}/generated/htloops/viewer_bundle.inc)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated/htloops)
add_custom_command(OUTPUT ${HTLOOPS_VIEWER_INC}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${HTLOOPS_VIEWER_JS} -DOUTPUT=${HTLOOPS_VIEWER_INC}
          -DNAME=kViewerJs -P ${CMAKE_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${HTLOOPS_VIEWER_JS} ${CMAKE_SOURCE_DIR}/viewer/embed.cmake
  COMMENT "Embedding viewer/dist/viewer.js")
target_sources(htloops_lib PRIVATE ${HTLOOPS_VIEWER_INC})
# The version of project() above, for `htloops --version` and the reports' "tool" object.
configure_file(${CMAKE_SOURCE_DIR}/src/htloops/report/version.hpp.in
               ${CMAKE_BINARY_DIR}/generated/htloops/report/version.hpp @ONLY)
target_include_directories(htloops_lib PRIVATE ${CMAKE_BINARY_DIR}/generated)

file(GLOB HTLOOPS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(htloops ${HTLOOPS_CLI_SOURCES})
target_include_directories(htloops PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(htloops PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(htloops PRIVATE htloops_lib CLI11::CLI11)

if(HTLOOPS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB HTLOOPS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(htloops_tests ${HTLOOPS_TEST_SOURCES})
  target_compile_options(htloops_tests PRIVATE ${HTLOOPS_WARNINGS})
  target_compile_definitions(htloops_tests PRIVATE
    HTLOOPS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    HTLOOPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HTLOOPS_BINARY="$<TARGET_FILE:htloops>"
    HTLOOPS_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  target_link_libraries(htloops_tests PRIVATE htloops_lib GTest::gtest_main)
  add_dependencies(htloops_tests htloops)
  include(GoogleTest)
  gtest_discover_tests(htloops_tests DISCOVERY_TIMEOUT 60)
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
