# fdit_core: scenes, validity, planners, maths, traces. Nothing here draws.
add_library(fdit_core STATIC
  common/content_hash.cpp
  common/input_error.cpp
  common/output_file.cpp
  common/rng.cpp
  common/yaml_access.cpp
  scene/generators.cpp
  scene/scene_file.cpp
  validity/box_motion.cpp
  validity/box_world.cpp
  validity/discrete_motion.cpp
  validity/make_checker.cpp
  validity/motion_checker.cpp
  problem/ompl_problem.cpp
  run/bench_record.cpp
  run/benchmark.cpp
  run/cost_curves.cpp
  run/plan_run.cpp
)
target_include_directories(fdit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdit_core
  PUBLIC fdit_ompl Eigen3::Eigen yaml-cpp
  PRIVATE fdit_warnings)
target_compile_definitions(fdit_core PUBLIC FDIT_VERSION="${PROJECT_VERSION}")

# Each area adds its sources to fdit_core from its own folder.
add_subdirectory(nn)        # nearest-neighbour indices and metrics
add_subdirectory(force)     # Coulomb force, ellipsoid shaping, k(q) and r(q)
add_subdirectory(planners)  # the EIT*-style core and FDIT*
add_subdirectory(trace)     # trace writer and reader
add_subdirectory(robot)     # robot model, kinematics, FCL collision checking
