# tooluse::sim — profile, DMP, engines, sensory vector. Box2D is PRIVATE:
# nothing outside this folder can include it.
add_library(sim STATIC
  profile.cc
  box2d_settings.cc
  dmp.cc
  kinematics.cc
  scene.cc
  scene_random.cc
  scene_rules.cc
  scene_readout.cc
  scene_engine.cc
  sensory.cc
  outcome.cc
  classic_frame.cc
  rest_outcome.cc
  motor_columns.cc
  engine_kind.cc
  catch_bound.cc
  analytic_engine.cc
  box2d_arm.cc
  box2d_bodies.cc
  box2d_engine.cc
  box2d_scene_engine.cc
  environment.cc
)
target_include_directories(sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim PUBLIC core PRIVATE box2d::box2d)
target_compile_definitions(sim PRIVATE TOOLUSE_ASSETS_DIR="${TOOLUSE_ASSETS_DIR}")
