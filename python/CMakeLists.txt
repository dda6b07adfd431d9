# The `lesplan` Python module (pybind11): lesplan/_lesplan*.so plus the package's Python files,
# assembled in ${CMAKE_CURRENT_BINARY_DIR}/lesplan so that the build tree is importable with
# PYTHONPATH=build/release/python. Built for /usr/bin/python3 (the interpreter Debian's python3-*
# packages serve) when it exists; -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the Python module is for")
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(lesplan_python MODULE NO_EXTRAS
  src/module.cpp
  src/graph_bindings.cpp
  src/sampler_bindings.cpp
  src/python_sampler.cpp
  src/environment_bindings.cpp
  src/planner_bindings.cpp
  src/bench_bindings.cpp
)
set_target_properties(lesplan_python PROPERTIES OUTPUT_NAME _lesplan
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lesplan)
target_link_libraries(lesplan_python PRIVATE lesplan::lesplan lesplan_benchtools)
# The OMPL pipelines of lesplan.bench run in the module's process: it links the OMPL backend.
if(TARGET lesplan_bench_ompl_linked)
  target_link_libraries(lesplan_python PRIVATE lesplan_bench_ompl_linked)
endif()
lesplan_warnings(lesplan_python)
# lesplan.__version__ is the project's VERSION (setup.py reads the same line of CMakeLists.txt).
set_source_files_properties(src/module.cpp PROPERTIES
  COMPILE_DEFINITIONS LESPLAN_VERSION="${PROJECT_VERSION}")
# The package: its Python files, the type stubs of the package and of the extension module, and
# py.typed (PEP 561: type checkers read the stubs).
set(LESPLAN_PYTHON_FILES lesplan/__init__.py lesplan/bench.py lesplan/__init__.pyi
  lesplan/_lesplan.pyi lesplan/bench.pyi lesplan/py.typed)
foreach(f ${LESPLAN_PYTHON_FILES})
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# Installed under the prefix, in the interpreter's layout: lib/pythonX.Y/dist-packages on Debian
# (on sys.path of /usr/bin/python3 for the prefixes /usr/local and /usr), else site-packages.
execute_process(COMMAND ${Python_EXECUTABLE} -c
  "import sys; v = 'python%d.%d' % sys.version_info[:2]; d = 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'; print('lib/' + v + '/' + d)"
  OUTPUT_VARIABLE default_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(LESPLAN_PYTHON_INSTALL_DIR "${default_python_dir}" CACHE STRING
  "Where `cmake --install` puts the lesplan Python package (relative: under the prefix)")
if(IS_ABSOLUTE "${LESPLAN_PYTHON_INSTALL_DIR}")
  set_target_properties(lesplan_python PROPERTIES INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
else()
  file(RELATIVE_PATH to_libdir /prefix/${LESPLAN_PYTHON_INSTALL_DIR}/lesplan
    /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(lesplan_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libdir}")
endif()
install(TARGETS lesplan_python LIBRARY DESTINATION ${LESPLAN_PYTHON_INSTALL_DIR}/lesplan)
install(FILES ${LESPLAN_PYTHON_FILES} DESTINATION ${LESPLAN_PYTHON_INSTALL_DIR}/lesplan)

if(LESPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# The module links the OMPL backend when it is built; tools/ompl installs its libraries (not
# exported: find_package(lesplan) consumers never need OMPL).
