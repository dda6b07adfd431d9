lesplan_add_library(lesplan_samplers samplers
  src/register_samplers.cpp
  src/informed_sampler.cpp
  src/halton_sequence.cpp
  src/relevant_vertex_set.cpp
  src/subtree_sizes.cpp
  src/les_objective.cpp
  src/local_sampling.cpp
  src/relevant_region_sampler.cpp
  src/les_sampler.cpp
)
target_link_libraries(lesplan_samplers PUBLIC lesplan::core)
