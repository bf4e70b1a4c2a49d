tooluse_test(learning_tests
  models/space_test.cc
  models/nearest_index_test.cc
  models/nearest_index_nanoflann_test.cc
  models/neighbour_ties_test.cc
  models/row_distances_test.cc
  models/bucketed_search_test.cc
  models/nearest_neighbour_model_test.cc
  models/truncated_least_squares_test.cc
  models/lbfgsb_minimizer_test.cc
  models/lwlr_model_test.cc
  models/input_rows_test.cc
  interest/competence_test.cc
  interest/progress_interest_test.cc
  interest/sagg_riac_test.cc
  agents/module_choice_test.cc
  agents/producer_choice_test.cc
  agents/module_graph_test.cc
  agents/learning_params_test.cc
  agents/condition_learning_test.cc
  agents/condition_test.cc
  agents/condition_examples_test.cc
  agents/hierarchical_agent_test.cc
  agents/plugins_test.cc
  evaluation/test_goal_set_test.cc
  evaluation/goal_answer_test.cc
  evaluation/competence_evaluation_test.cc
  experiment/exploration_measure_test.cc
  experiment/space_grid_test.cc
  experiment/goal_space_grids_test.cc
  experiment/behaviour_measure_test.cc
  experiment/trial_test.cc
  experiment/experiment_test.cc
  experiment/run_session_test.cc
  experiment/run_writer_test.cc
  experiment/run_evaluation_test.cc
  experiment/sample_columns_test.cc
)
# nanoflann: the yardstick of models/nearest_index_nanoflann_test.cc.
target_link_libraries(learning_tests PRIVATE learning nanoflann::nanoflann)

# The built-ins' run folders, byte for byte as before conditions became files.
add_test(NAME builtin_identity
         COMMAND ${TOOLUSE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/agents/builtin_identity_test.py
                 $<TARGET_FILE:tooluse> ${PROJECT_SOURCE_DIR})
set_tests_properties(builtin_identity PROPERTIES TIMEOUT 600)
