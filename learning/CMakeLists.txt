# tooluse::learning — sensorimotor and interest models, modules, agents,
# conditions, measures, the trial runner and its outputs (SPEC §4-§7).
find_package(cereal REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(learning STATIC
  random.cc
  space.cc
  tight_kd_tree.cc
  bucketed_search.cc
  nearest_index.cc
  neighbour_ties.cc
  nearest_neighbour_model.cc
  competence.cc
  random_interest.cc
  progress_interest.cc
  sagg_riac.cc
  choice_ties.cc
  learning_params.cc
  module.cc
  module_choice.cc
  producer_choice.cc
  module_graph.cc
  condition.cc
  flat_agent.cc
  hierarchical_agent.cc
  exploration_measure.cc
  behaviour_measure.cc
  trial.cc
  run_writer.cc
  checkpoint.cc
  experiment.cc
)
target_include_directories(learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(learning PUBLIC sim core nlohmann_json::nlohmann_json
                               PRIVATE cereal::cereal)
target_compile_definitions(learning PRIVATE TOOLUSE_VERSION="${PROJECT_VERSION}")
