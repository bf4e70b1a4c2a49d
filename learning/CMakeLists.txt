# tooluse::learning — sensorimotor and interest models, modules, agents,
# conditions, measures, the trial runner and its outputs (docs/model.md §4-§7), one
# folder per layer: models/ (nearest-neighbour models and their index),
# interest/ (competence and interest models, SAGG-RIAC), agents/ (modules,
# choices, module graphs, conditions, the flat and hierarchical agents),
# experiment/ (measures, the trial, its run folder and resume).
find_package(cereal REQUIRED)
find_package(nlohmann_json REQUIRED)
# L-BFGS-B 3.0, the Fortran library Debian's scipy links (liblbfgsb-dev ships
# neither a CMake package nor a .pc file): the LWLR model's inverse
# (learning/models/lbfgsb_minimizer.h).
find_library(LBFGSB_LIBRARY lbfgsb REQUIRED)

add_library(learning STATIC
  models/random.cc
  models/space.cc
  models/row_distances.cc
  models/tight_kd_tree.cc
  models/bucketed_search.cc
  models/nearest_index.cc
  models/neighbour_ties.cc
  models/input_rows.cc
  models/nearest_neighbour_model.cc
  models/truncated_least_squares.cc
  models/lbfgsb_minimizer.cc
  models/lwlr_model.cc
  interest/competence.cc
  interest/random_interest.cc
  interest/progress_interest.cc
  interest/sagg_riac.cc
  agents/choice_ties.cc
  agents/learning_params.cc
  agents/module_model.cc
  agents/module.cc
  agents/module_choice.cc
  agents/producer_choice.cc
  agents/module_graph.cc
  agents/condition_learning.cc
  agents/condition.cc
  agents/flat_agent.cc
  agents/hierarchical_agent.cc
  evaluation/test_goal_set.cc
  evaluation/goal_answer.cc
  evaluation/competence_evaluation.cc
  experiment/exploration_measure.cc
  experiment/space_grid.cc
  experiment/goal_space_grids.cc
  experiment/behaviour_measure.cc
  experiment/trial.cc
  experiment/run_writer.cc
  experiment/checkpoint.cc
  experiment/run_evaluation.cc
  experiment/sample_columns.cc
  experiment/run_session.cc
  experiment/experiment.cc
)
target_include_directories(learning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(learning PUBLIC sim core nlohmann_json::nlohmann_json
                               PRIVATE cereal::cereal ${LBFGSB_LIBRARY})
target_compile_definitions(learning PRIVATE TOOLUSE_VERSION="${PROJECT_VERSION}")
