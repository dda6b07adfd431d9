# cmake -DCXX=COMPILER -DFLAGS="FLAG ..." -DWORK=DIR -P warnings_are_errors.cmake
# Compiles one snippet per bug-pointing warning with the project's flags; each must fail with an
# error that names the warning (GCC: [-Werror=NAME], Clang: [-Werror,-WNAME]).
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
file(MAKE_DIRECTORY "${WORK}")

function(expect_error name code)
  set(source "${WORK}/${name}.cpp")
  file(WRITE "${source}" "${code}\n")
  execute_process(COMMAND ${CXX} -std=c++20 ${flags} -c "${source}" -o "${WORK}/${name}.o"
    RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(status EQUAL 0)
    message(FATAL_ERROR "${name}: compiled without an error")
  endif()
  if(NOT err MATCHES "error:[^\n]*-Werror[=,]-?W?${name}")
    message(FATAL_ERROR "${name}: the compiler failed, but not on -W${name}:\n${err}")
  endif()
  message(STATUS "${name}: an error, as it should be")
endfunction()

expect_error(implicit-fallthrough
  "int f(int x) { int y = 0; switch (x) { case 0: y = 1; case 1: y += 2; break; default: break; } return y; }")
expect_error(switch
  "enum class E { kA, kB }; int f(E e) { switch (e) { case E::kA: return 1; } return 0; }")
expect_error(return-type
  "int f(int x) { if (x > 0) return 1; }")
expect_error(misleading-indentation
  "int f(int x) {\n  int y = 0;\n  if (x > 0)\n    y = 1;\n    y += 2;\n  return y;\n}")
