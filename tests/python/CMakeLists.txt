# The Python module's tests: pytest (Debian's python3-pytest) on the built module, one ctest per
# file, run from the source root with the built CLI to compare against. With the module off
# (SPANBENCH_WITH_PYTHON=OFF) there are none; with it on but not buildable, one test fails and
# says why, so a missing package is never a silent skip.
if(SPANBENCH_WITH_PYTHON STREQUAL "OFF")
  return()
endif()
if(NOT SPANBENCH_PYTHON_BUILT)
  set(_why "the Python module was not built: install pybind11-dev python3-dev (tools/run does)")
  add_test(NAME PythonModule.NotBuilt COMMAND ${CMAKE_COMMAND} -E echo
           "${_why} or configure with -DSPANBENCH_WITH_PYTHON=OFF")
  set_tests_properties(PythonModule.NotBuilt PROPERTIES WILL_FAIL ON)
  return()
endif()
foreach(_file loop experiment bad_arguments)
  add_test(NAME PythonModule.${_file}
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SPANBENCH_PYTHON_PATH}
                   SPANBENCH_CLI=$<TARGET_FILE:spanbench> PYTHONDONTWRITEBYTECODE=1
                   ${SPANBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_file}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(PythonModule.${_file} PROPERTIES TIMEOUT 120)
endforeach()
# The README's example runs as written, from the source root.
add_test(NAME PythonModule.example
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SPANBENCH_PYTHON_PATH}
                 PYTHONDONTWRITEBYTECODE=1 ${SPANBENCH_PYTHON_EXECUTABLE}
                 tools/examples/localize_in_python.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(PythonModule.example PROPERTIES TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "ConstantVelocity +ATE mean [0-9.]+ m")
