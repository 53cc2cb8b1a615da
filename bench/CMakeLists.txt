# Benchmarks: programs that print ratios measured in one run (not timed tests).

# Exact k-NN: PointIndex (k-d tree, scan) vs OMPL's GNAT and nanoflann (src/fdit/nn); the one
# place nanoflann is used, as a yardstick.
find_package(nanoflann REQUIRED)
add_executable(fdit_bench_knn knn_bench.cpp)
target_link_libraries(fdit_bench_knn PRIVATE fdit::nn fdit::force fdit::common fdit_ompl nanoflann::nanoflann fdit_warnings)

# Trace encode/decode throughput and size per 1000 queries in R^2/R^8/R^16 (src/fdit/trace).
add_executable(fdit_bench_trace trace_bench.cpp)
target_link_libraries(fdit_bench_trace PRIVATE fdit::trace fdit::common fdit_test_support fdit_warnings)

# Opening a trace at a moment as users do: whole `fdit render`, `fdit inspect --screenshot`
# and `fdit trace validate` processes, early and last query, with and without TRACE.fdidx.
add_executable(fdit_bench_trace_open trace_open_bench.cpp)
target_link_libraries(fdit_bench_trace_open PRIVATE fdit::trace fdit_warnings)

# The planner core on its own index vs on OMPL's GNAT, the cost of tracing, the time per
# neighbour query and FDIT*'s overhead (src/fdit/planners); `fdit_bench_planner --help`.
add_executable(fdit_bench_planner planner_bench.cpp bench_child.cpp)
target_link_libraries(fdit_bench_planner PRIVATE fdit::planners fdit::run fdit::scene fdit::trace fdit::common fdit::force fdit_warnings)

# The programs that time drawing, with the drawing stages only (FDIT_VIZ).
if(FDIT_VIZ)
  # Time per 1200x1200 slice frame, PNG and SVG (viz/fdit/viz/slice), on frames of short FDIT*
  # runs (planned in-process, traced, replayed as `fdit render` replays them).
  add_executable(fdit_bench_render render_bench.cpp)
  target_link_libraries(fdit_bench_render PRIVATE fdit::viz_render fdit::viz_replay
    fdit::viz_slice fdit::planners fdit::run fdit::scene fdit::trace fdit::common fdit_warnings)

  # The robot scene: FCL collision checks per second, the 3D frame and a 20-ghost path image
  # (src/fdit/robot, viz/fdit/viz/arm3d).
  add_executable(fdit_bench_robot robot_bench.cpp)
  target_link_libraries(fdit_bench_robot PRIVATE fdit::viz_arm3d fdit::viz_osmesa fdit::scene
    fdit::robot fdit::common fdit_warnings)

  # A query step in 3D: render3d's 1024x768 frame and the inspector's frames with the 3D view
  # on (viz/fdit/viz/arm3d, gl, inspector), against issue 19's budgets.
  add_executable(fdit_bench_query3d query3d_bench.cpp)
  target_link_libraries(fdit_bench_query3d PRIVATE fdit::viz_arm3d fdit::viz_osmesa
    fdit::viz_inspector_offscreen fdit::viz_replay fdit_warnings)

  # The inspector's frame after a jump to a query early, midway and late in a run, in one
  # session (viz/fdit/viz/inspector), against issue 21's 40 ms.
  add_executable(fdit_bench_inspector_jump inspector_jump_bench.cpp)
  target_link_libraries(fdit_bench_inspector_jump PRIVATE fdit::viz_inspector_offscreen
    fdit_warnings)
endif()
