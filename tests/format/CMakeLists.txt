# Every C++ source of the project follows .clang-format (Google based, column 100).
add_test(NAME format.ClangFormatClean
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${CMAKE_SOURCE_DIR})
