# The `mote` Python extension (_mote), built by scikit-build-core from the
# repository root's pyproject.toml, or by hand:
#   cmake -S python -B build/python-dev -DPython_EXECUTABLE=v/bin/python
#
# nanobind rather than pybind11: its nb::ndarray hands numpy a read-only view
# of a column with an owner (the World) and no copy, it compiles several
# times faster and its modules are a fraction of the size.
cmake_minimum_required(VERSION 3.25)
project(mote_python LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ON: link an installed Mote (cmake --install; find_package through
# CMAKE_PREFIX_PATH). OFF: build the libraries from this checkout.
option(MOTE_PYTHON_USE_PACKAGE "Link the installed mote CMake package instead of building ../" OFF)

if(MOTE_PYTHON_USE_PACKAGE)
  find_package(mote CONFIG REQUIRED COMPONENTS core io render)
else()
  # The static libraries end up inside a shared extension: they must be
  # position-independent. Only the libraries: no tests, tools or editor.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  set(MOTE_BUILD_TESTS OFF)
  set(MOTE_BUILD_APPS OFF)
  set(MOTE_BUILD_EDITOR OFF)
  set(MOTE_BUILD_BENCHMARKS OFF)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_BINARY_DIR}/mote-src EXCLUDE_FROM_ALL)
endif()

find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# nanobind comes from the package index (pip), not from Debian: ask the
# interpreter where its CMake files are.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_mote NB_STATIC
  src/module.cpp
  src/errors.cpp
  src/world.cpp
  src/scene.cpp
  src/views.cpp
  src/stats.cpp
  src/snapshots.cpp
  src/render.cpp
)
# The same floating-point rules as the libraries (cmake/MoteWarnings.cmake):
# no contraction into FMA, so the module's own arithmetic is the CLI's.
target_compile_options(_mote PRIVATE -ffp-contract=off)
target_link_libraries(_mote PRIVATE mote::core mote::io mote::render_data)
if(TARGET mote::render)
  target_link_libraries(_mote PRIVATE mote::render)
  target_compile_definitions(_mote PRIVATE MOTE_PYTHON_WITH_RENDER)
endif()

# Type hints for the extension (_mote.pyi, nanobind's stub generator run on
# the module just built), so editors and type checkers know its signatures.
nanobind_add_stub(_mote_stub
  MODULE _mote
  OUTPUT _mote.pyi
  PYTHON_PATH $<TARGET_FILE_DIR:_mote>
  DEPENDS _mote)

# A component of its own: the wheel takes only it (pyproject.toml's
# install.components), never what the libraries' own install rules add.
install(TARGETS _mote LIBRARY DESTINATION . COMPONENT python)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_mote.pyi DESTINATION . COMPONENT python)
