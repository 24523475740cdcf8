# The Python module htloops._htloops (pybind11 from Debian's pybind11-dev), built into
# <build>/python/htloops/ beside links to the package's Python files, so that
# PYTHONPATH=<build>/python imports the package from the build tree.
#
# The interpreter: a PATH may lead to another Python (a pyenv shim, say) than the one the
# module is for; without -DPython_EXECUTABLE=..., Debian's /usr/bin/python3 when it exists.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimization (minutes of serial LTO for no measured gain here).
pybind11_add_module(_htloops NO_EXTRAS module.cpp)
target_compile_options(_htloops PRIVATE ${HTLOOPS_WARNINGS})
target_link_libraries(_htloops PRIVATE htloops_core)
if(TARGET htloops_render)
  target_link_libraries(_htloops PRIVATE htloops_render)
  target_compile_definitions(_htloops PRIVATE HTLOOPS_PYTHON_RENDER)
endif()
if(HTLOOPS_WITH_DLS)
  target_compile_definitions(_htloops PRIVATE HTLOOPS_PYTHON_DLS)
endif()
set(HTLOOPS_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/htloops)
set_target_properties(_htloops PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HTLOOPS_PY_PACKAGE})
file(MAKE_DIRECTORY ${HTLOOPS_PY_PACKAGE})
file(GLOB HTLOOPS_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/htloops/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/htloops/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/htloops/py.typed)
foreach(f ${HTLOOPS_PY_FILES})
  get_filename_component(n ${f} NAME)
  file(CREATE_LINK ${f} ${HTLOOPS_PY_PACKAGE}/${n} SYMBOLIC)
endforeach()

# For the tests (tests/CMakeLists.txt).
set(HTLOOPS_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
set(HTLOOPS_PYTHONPATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
