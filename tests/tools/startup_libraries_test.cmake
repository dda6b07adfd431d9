# Which shared libraries `lesplan` maps (the dynamic loader's LD_DEBUG=files report, dlopen'ed
# libraries included): `--version` maps none of lesplan's libraries, `plan` neither OMPL nor MPI,
# and a bench with an ompl:* pipeline loads the OMPL backend, whose libompl then binds none of its
# Eigen calls to lesplan's libraries (LD_DEBUG=bindings with LD_BIND_NOW=1, which resolves every
# call at load time). Not timed: start-up time is measured in BENCHMARKS.md.
# Usage: cmake -DLESPLAN=... -DWORK_DIR=... -DWITH_OMPL=ON|OFF -P startup_libraries_test.cmake
cmake_minimum_required(VERSION 3.25)

# Runs `lesplan ARGN` with the loader's debug output `what` into out_var (stderr and stdout);
# fails unless the exit status is one of `statuses`.
function(run_lesplan out_var what statuses)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=${what} LD_BIND_NOW=1 ${LESPLAN} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc IN_LIST statuses)
    message(FATAL_ERROR "lesplan ${ARGN} exited with ${rc}:\n${out}${err}")
  endif()
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

# Fails when `text` (the loader's report of `command`) names a file matching `regex`.
function(require_not_loaded text regex command)
  string(REGEX MATCHALL "file=[^ \n]*" files "${text}")
  foreach(f ${files})
    if(f MATCHES "${regex}")
      message(FATAL_ERROR "${command} loaded ${f}")
    endif()
  endforeach()
endfunction()

set(heavy "libompl|liblesplan_ompl|liblesplan_bench_|libmpi|libopen-pal|libopen-rte|libboost_")
file(MAKE_DIRECTORY ${WORK_DIR})

run_lesplan(out files "0" --version)
require_not_loaded("${out}" "${heavy}|liblesplan" "lesplan --version")
if(NOT out MATCHES "lesplan [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "lesplan --version printed no version:\n${out}")
endif()

# One iteration finds no solution: exit status 1.
run_lesplan(out files "0;1" plan --env potential-2d --iterations 1 --quiet)
require_not_loaded("${out}" "${heavy}" "lesplan plan")
if(NOT out MATCHES "file=[^ \n]*liblesplan_core")
  message(FATAL_ERROR "lesplan plan: no liblesplan_core in the loader's report:\n${out}")
endif()

if(WITH_OMPL)
  file(WRITE ${WORK_DIR}/ompl.yaml "name: startup-ompl\ntime: 0.05\ntrials: 1\n"
    "environments: [potential-2d]\npipelines: [{name: 'ompl:InformedRRTstar'}]\n")
  run_lesplan(out bindings "0" bench ompl.yaml --db ompl.db --dry-run)
  if(NOT out MATCHES "liblesplan_bench_ompl")
    message(FATAL_ERROR "lesplan bench with an ompl pipeline did not load the backend:\n${out}")
  endif()
  string(REGEX MATCHALL "binding file [^ ]*libompl[^ ]* [^ ]+ to [^ ]*liblesplan[^\n]*" ours
    "${out}")
  foreach(b ${ours})
    if(b MATCHES "symbol `_Z[A-Z]*N5Eigen|symbol `_ZN?K5Eigen")
      message(FATAL_ERROR "libompl binds Eigen to lesplan's copy: ${b}")
    endif()
  endforeach()
endif()
message(STATUS "lesplan maps only what each command uses")
