# Installs the build tree into PREFIX, then imports the installed lesplan module (not the build
# tree's) with PYTHON and plans with it.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
# The type stubs and the PEP 561 marker are installed with the package.
foreach(f __init__.pyi _lesplan.pyi bench.pyi py.typed)
  if(NOT EXISTS ${PREFIX}/${PYTHON_DIR}/lesplan/${f})
    message(FATAL_ERROR "cmake --install did not install lesplan/${f}")
  endif()
endforeach()
set(script "import lesplan, sys; assert lesplan.__file__.startswith(sys.argv[1]), lesplan.__file__; p = lesplan.Planner(lesplan.Environment('potential-2d'), sampler='les', seed=1); s = p.run(iterations=2000); print('installed module %s: best cost %.4f' % (lesplan.__version__, s.best_cost))")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONHOME PYTHONPATH=${PREFIX}/${PYTHON_DIR}
  ${PYTHON} -c "${script}" ${PREFIX}/${PYTHON_DIR}/lesplan
  WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "importing the installed lesplan module failed (${rc})")
endif()
