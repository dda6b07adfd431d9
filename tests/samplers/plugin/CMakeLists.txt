# An out-of-tree sampler plugin, built the way a user would build one: a MODULE library that
# includes only the public (installed-layout) headers <lesplan/core/...> and exports
# lesplan_register_plugin. The tests load it with lesplan::loadPlugin().
add_library(lesplan_example_sampler_plugin MODULE example_sampler_plugin.cpp)
target_link_libraries(lesplan_example_sampler_plugin PRIVATE lesplan::core)
set_target_properties(lesplan_example_sampler_plugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
lesplan_warnings(lesplan_example_sampler_plugin)
