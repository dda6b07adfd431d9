# Every C++ source of the project follows .clang-format (Google based, column 100).
add_test(NAME format.ClangFormatClean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${CMAKE_SOURCE_DIR})

# The warnings that point at bugs stop the build (LESPLAN_WARNING_FLAGS): each snippet of
# warnings_are_errors.cmake fails to compile with the project's flags, naming its warning.
string(REPLACE ";" " " lesplan_warning_flags "${LESPLAN_WARNING_FLAGS}")
add_test(NAME format.WarningsThatPointAtBugsAreErrors
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${lesplan_warning_flags}"
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/warnings -P ${CMAKE_CURRENT_SOURCE_DIR}/warnings_are_errors.cmake)
