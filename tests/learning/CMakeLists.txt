tooluse_test(learning_tests
  space_test.cc
  nearest_index_test.cc
  neighbour_ties_test.cc
  bucketed_search_test.cc
  nearest_neighbour_model_test.cc
  competence_test.cc
  progress_interest_test.cc
  sagg_riac_test.cc
  module_choice_test.cc
  producer_choice_test.cc
  module_graph_test.cc
  learning_params_test.cc
  condition_test.cc
  condition_examples_test.cc
  hierarchical_agent_test.cc
  exploration_measure_test.cc
  behaviour_measure_test.cc
  trial_test.cc
  experiment_test.cc
)
target_link_libraries(learning_tests PRIVATE learning)

# The built-ins' run folders, byte for byte as before conditions became files.
add_test(NAME builtin_identity
         COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/builtin_identity_test.py
                 $<TARGET_FILE:tooluse> ${PROJECT_SOURCE_DIR})
set_tests_properties(builtin_identity PROPERTIES TIMEOUT 600)
