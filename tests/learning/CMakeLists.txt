tooluse_test(learning_tests
  nearest_index_test.cc
  bucketed_search_test.cc
  nearest_neighbour_model_test.cc
  competence_test.cc
  progress_interest_test.cc
  sagg_riac_test.cc
  module_choice_test.cc
  tool_choice_test.cc
  learning_params_test.cc
  condition_test.cc
  hierarchical_agent_test.cc
  exploration_measure_test.cc
  behaviour_measure_test.cc
  trial_test.cc
  experiment_test.cc
)
target_link_libraries(learning_tests PRIVATE learning)
