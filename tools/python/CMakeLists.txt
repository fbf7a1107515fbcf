# The Python module `spanbench` (pybind11): the compiled part spanbench._spanbench and the pure
# Python package around it (spanbench/__init__.py), built into <build>/python/spanbench so that
# PYTHONPATH=<build>/python imports it, and installed with the rest.
#
# SPANBENCH_WITH_PYTHON: AUTO (the default) builds it when Debian's pybind11-dev and
# python3-dev are found, ON requires them, OFF skips it.
set(SPANBENCH_WITH_PYTHON AUTO CACHE STRING "Build the Python module: AUTO, ON or OFF")
set_property(CACHE SPANBENCH_WITH_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(SPANBENCH_WITH_PYTHON STREQUAL "OFF")
  message(STATUS "spanbench: Python module off (SPANBENCH_WITH_PYTHON=OFF)")
  return()
endif()

# Debian's interpreter, whose numpy and pytest the packages install (not one earlier on PATH).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  set(_why "needs pybind11-dev and python3-dev (tools/run installs them)")
  if(SPANBENCH_WITH_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "spanbench: SPANBENCH_WITH_PYTHON=ON ${_why}")
  endif()
  message(STATUS "spanbench: Python module not built: it ${_why}")
  set(SPANBENCH_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "spanbench: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(_package ${CMAKE_BINARY_DIR}/python/spanbench)
pybind11_add_module(spanbench_py MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/bind_world.cpp
  src/bind_flight.cpp
  src/bind_map.cpp
  src/bind_localize.cpp
  src/bind_experiment.cpp
  src/python_localizer.cpp
)
set_target_properties(spanbench_py PROPERTIES OUTPUT_NAME _spanbench
  LIBRARY_OUTPUT_DIRECTORY ${_package}
  # Installed in P/lib/pythonX.Y/dist-packages/spanbench, the localizer library in P/lib.
  INSTALL_RPATH "$ORIGIN/../../..")
target_link_libraries(spanbench_py PRIVATE spanbench_loop)
target_compile_definitions(spanbench_py PRIVATE SPANBENCH_VERSION="${PROJECT_VERSION}"
  SPANBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPANBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
spanbench_configure_target(spanbench_py)

# The pure Python part, copied beside the compiled one at every build.
set(_sources ${CMAKE_CURRENT_SOURCE_DIR}/spanbench/__init__.py)
add_custom_command(TARGET spanbench_py POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_sources} ${_package}/
  COMMENT "spanbench: Python package into ${_package}")

set(SPANBENCH_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS spanbench_py LIBRARY DESTINATION ${SPANBENCH_PYTHON_INSTALL_DIR}/spanbench)
install(FILES ${_sources} DESTINATION ${SPANBENCH_PYTHON_INSTALL_DIR}/spanbench)

set(SPANBENCH_PYTHON_BUILT ON PARENT_SCOPE)
set(SPANBENCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(SPANBENCH_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
