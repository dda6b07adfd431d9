# The Python module's tests: each pytest file is a ctest test (run with /usr/bin/python3 against
# the build tree), and the Python sampler runs through the C++ sampler conformance suite in an
# executable that embeds the interpreter.
file(GLOB pytest_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
set(plugin "")
if(TARGET path_bias)
  set(plugin "LESPLAN_PATH_BIAS_PLUGIN=$<TARGET_FILE:path_bias>")
endif()
foreach(file ${pytest_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/..:${CMAKE_SOURCE_DIR}/python/tests;LESPLAN_CLI=$<TARGET_FILE:lesplan_cli>;LESPLAN_SOURCE_DIR=${CMAKE_SOURCE_DIR};LESPLAN_BUILD_DIR=${CMAKE_BINARY_DIR};LESPLAN_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp;${plugin}")
endforeach()
# test_pip_install runs `pip install .` from this build tree (its module target, already built)
# into a fresh venv, and imports the installed package with a clean environment.
# These run experiments or planners on two threads: ctest -j2 runs them alone.
set_tests_properties(python.test_bench python.test_readme_example python.test_planner PROPERTIES
  PROCESSORS 2)

lesplan_add_test(python_sampler_conformance SOURCES python_sampler_conformance_test.cpp
  LIBS lesplan::lesplan lesplan::testing pybind11::embed)
target_compile_definitions(python_sampler_conformance PRIVATE
  LESPLAN_PYTHON_PATH="${CMAKE_CURRENT_BINARY_DIR}/..:${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(python_sampler_conformance lesplan_python)

add_test(NAME readme.PythonExamplesMatchTheReadme
  COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/readme/check_readme_sync.py --fence python
          ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs
          --sources ${CMAKE_CURRENT_SOURCE_DIR}/path_bias.py
          ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.py
          ${CMAKE_SOURCE_DIR}/examples/python/plan_and_compare.py)

# `cmake --install` puts the module where docs/python.md says, and it imports from there (for an
# install directory under the prefix).
if(NOT IS_ABSOLUTE "${LESPLAN_PYTHON_INSTALL_DIR}")
add_test(NAME install.PythonModuleImportsAndPlans
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${LESPLAN_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_import.cmake)
set_tests_properties(install.PythonModuleImportsAndPlans PROPERTIES TIMEOUT 900
  PASS_REGULAR_EXPRESSION "installed module ${PROJECT_VERSION}: best cost [0-9.]+")
endif()
