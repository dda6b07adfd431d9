# lesplan_view: `lesplan view` (one self-contained HTML file per run or set of runs, three.js
# inlined from Debian's libjs-three), the data `lesplan plan --out` writes for it, and the views
# of `lesplan bench -o`.
set(LESPLAN_THREE_DIR "/usr/share/javascript/three" CACHE PATH
    "three.js r111 (Debian libjs-three): three.min.js and examples/js/controls/OrbitControls.js")
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DHTML=${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
          -DJS=${CMAKE_CURRENT_SOURCE_DIR}/viewer.js -DOUT=${assets_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS viewer.html viewer.js embed_assets.cmake
  COMMENT "Embedding the viewer's page and script")
add_library(lesplan_view STATIC view_data.cpp view_page.cpp bench_views.cpp ${assets_cpp})
target_include_directories(lesplan_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..
  PRIVATE ${PROJECT_SOURCE_DIR}/environments/robot/src)
target_link_libraries(lesplan_view PUBLIC lesplan::lesplan lesplan_benchtools
  nlohmann_json::nlohmann_json)
target_compile_definitions(lesplan_view PRIVATE LESPLAN_THREE_DIR="${LESPLAN_THREE_DIR}")
lesplan_warnings(lesplan_view)
