cmake_minimum_required(VERSION 3.25)
project(lesplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Shared libraries by default: plugins (dlopen'ed modules) then share one copy of the framework's
# registries and type information with the host program.
option(BUILD_SHARED_LIBS "Build lesplan's libraries as shared libraries" ON)
option(LESPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LESPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LESPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LESPLAN_WITH_OMPL "Build the OMPL comparison backend" OFF)
option(LESPLAN_WITH_MPI "lesplan bench over the ranks of an MPI launch (OpenMPI; mpirun, srun)" OFF)
option(LESPLAN_WITH_PYTHON "Build the lesplan Python module (pybind11; python/)" OFF)
option(LESPLAN_FUZZ "Build the libFuzzer targets of the file readers (needs clang; ctest label fuzz)" OFF)
option(LESPLAN_SLOW_TESTS "Build the test programs labelled slow (a sanitizer pass skips them)" ON)

# Sanitizer builds stop at the first report: ASan halts by default, and UBSan's checks do not
# recover (the test fails instead of printing a warning). LESPLAN_SANITIZED tells the tests to
# run their small-budget mode (tests/test_util.h: testBudget).
if(LESPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(LESPLAN_SANITIZED)
endif()
# The libraries that `lesplan` loads on demand (tools/) resolve every symbol at link time, except in
# sanitizer builds: clang links the sanitizer runtime into executables only.
set(LESPLAN_NO_UNDEFINED "")
if(NOT LESPLAN_SANITIZE)
  set(LESPLAN_NO_UNDEFINED -Wl,--no-undefined)
endif()
# libFuzzer's coverage instrumentation for every library (the fuzz targets link the driver).
if(LESPLAN_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # header-only Boost Graph Library
find_package(nanoflann REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for the project's own targets only.
# Each shared library binds calls to the functions it defines to its own definitions
# (-Bsymbolic-functions). Without it, the dynamic linker lets any library loaded earlier
# interpose template instantiations we also instantiate: with libompl in the process, Eigen's
# JacobiSVD from OMPL's build replaced ours and the Informed sampler's rotation came out zero
# (every hyperspheroid sample at the centre). tests/ompl guards against that. The reverse: `lesplan`
# loads libompl after our libraries (on demand, tools/bench_lib/tool_module.h), and libompl then
# bound its Eigen calls (JacobiSVD, ColPivHouseholderQR, ...) to liblesplan_samplers' copies.
# cmake/local-eigen.map keeps every library's Eigen instantiations out of its dynamic symbol table,
# so that neither side can bind to the other's (tests/tools/startup_libraries_test.cmake checks
# libompl's bindings); hidden visibility with export macros would rule out the rest.
if(BUILD_SHARED_LIBS)
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -Wl,-Bsymbolic-functions"
    " -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/local-eigen.map")
endif()

# The project's warnings. Those that point at a bug are errors: a case that falls through to the
# next without [[fallthrough]], a switch over an enum that misses an enumerator, a non-void
# function that can end without a return, indentation that misleads about a branch
# (tests/format/warnings_are_errors.cmake checks that each stops the build).
set(LESPLAN_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wno-unused-parameter -Wimplicit-fallthrough
  -Werror=implicit-fallthrough -Werror=switch -Werror=return-type -Werror=misleading-indentation)
function(lesplan_warnings target)
  target_compile_options(${target} PRIVATE ${LESPLAN_WARNING_FLAGS})
endfunction()

# lesplan_add_library(TARGET EXPORT_NAME sources...): a library of the framework with its
# lesplan::EXPORT_NAME alias, public include/ folder, project warnings and install rules.
function(lesplan_add_library target export_name)
  add_library(${target} ${ARGN})
  add_library(lesplan::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  lesplan_warnings(${target})
  install(TARGETS ${target} EXPORT lesplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(core)
add_subdirectory(samplers)
add_subdirectory(processing)
add_subdirectory(collision)
add_subdirectory(environments)
add_subdirectory(tools)
if(LESPLAN_WITH_OMPL)
  add_subdirectory(tools/ompl)
endif()

# lesplan::testing (the conformance suites for plugin authors, tests/testing) needs GoogleTest: it
# is built and installed whenever the tests are built, and otherwise when GoogleTest is found.
if(LESPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
else()
  find_package(GTest QUIET)
endif()
if(GTest_FOUND)
  set(LESPLAN_WITH_TESTING ON)
  add_subdirectory(tests/testing)
else()
  set(LESPLAN_WITH_TESTING OFF)
endif()

if(LESPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After tests/: the Python tests use its lesplan_add_test() and the README plugin's target.
if(LESPLAN_WITH_PYTHON)
  add_subdirectory(python)
endif()

# ---- install / export: find_package(lesplan) + lesplan::lesplan ----
install(EXPORT lesplanTargets NAMESPACE lesplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lesplan)
configure_package_config_file(cmake/lesplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lesplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lesplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lesplanConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lesplanConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/lesplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lesplan)
