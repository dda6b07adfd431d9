# The 3-D viewer: its data against RobotModel's forward kinematics and the scenes, `lesplan
# plan --out`, `lesplan view` and `lesplan bench -o` end to end, and the page in headless
# Chromium (skipped, exit status 77, when Chromium is missing; tools/install-deps installs it).
lesplan_add_test(view_data_test
  SOURCES view_data_test.cpp view_page_escape_test.cpp
  LIBS lesplan_view)
target_compile_definitions(view_data_test PRIVATE LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>")
add_dependencies(view_data_test lesplan_cli)

add_test(NAME view_browser_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.py
          $<TARGET_FILE:lesplan_cli> ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(view_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The plots' statistics: medians and quartiles with unsolved runs as +inf, as the report's, and
# the 95 % confidence interval of the median against brute force.
add_test(NAME plot_bench_statistics_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_bench_statistics_test.py
          ${CMAKE_SOURCE_DIR}/tools)

# plot_bench.py on the database of a small `lesplan bench`: the figure files, and the time grid
# from before the first solutions to the budget.
add_test(NAME plot_bench_database_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_bench_database_test.py
          $<TARGET_FILE:lesplan_cli> ${CMAKE_SOURCE_DIR}/tools ${CMAKE_CURRENT_BINARY_DIR}/plot_db)
set_tests_properties(plot_bench_database_test PROPERTIES TIMEOUT 300)
