# Test suites of the executables (fdit_add_test: ../CMakeLists.txt).
# Each runs `fdit` (and `fdit-inspect` when it is built) as a user does and checks what it
# printed and wrote.
# The commands that draw are tested only where the build has them (FDIT_VIZ).
set(sources test_cli.cpp test_bench_cli.cpp test_trace_cli.cpp test_hardening_cli.cpp
            test_programs_cli.cpp)
set(libs fdit::bench fdit::plan_protocol fdit::trace fdit::scene fdit_test_support
         nlohmann_json::nlohmann_json)
if(FDIT_VIZ)
  list(APPEND sources test_render_cli.cpp test_gallery_cli.cpp test_render3d_cli.cpp
                      test_inspect_cli.cpp test_browser_pages.cpp test_outputs_cli.cpp
                      test_limits_cli.cpp
                      test_web_inspector.cpp test_pick_index.cpp)
  # OSMesa for the GL code the inspector's pieces call (the gallery no longer brings it).
  list(APPEND libs fdit::viz_gallery fdit::viz_inspector fdit::viz_osmesa fdit_test_support_viz)
endif()
fdit_add_test(fdit_test_apps SOURCES ${sources} LIBS ${libs})
add_dependencies(fdit_test_apps fdit)
# The web inspector scripts/web.sh builds (a build of its own, with Emscripten).
target_compile_definitions(fdit_test_apps PRIVATE
  FDIT_WEB_PAGE="${PROJECT_SOURCE_DIR}/build-web/fdit-inspect.html")
if(TARGET fdit-inspect)
  target_compile_definitions(fdit_test_apps PRIVATE FDIT_INSPECT_BINARY="$<TARGET_FILE:fdit-inspect>")
  add_dependencies(fdit_test_apps fdit-inspect)
endif()

# A real single-node Slurm cluster on localhost runs a campaign as a job array and merges it
# (scripts/slurm/); skipped (exit 77) without slurm-wlm and munge or without root.
add_test(NAME Slurm.AJobArrayOfShardsAndItsMergeGiveTheOneProcessTable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_bench_test.sh $<TARGET_FILE:fdit>
          ${FDIT_TEST_TMPDIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.AJobArrayOfShardsAndItsMergeGiveTheOneProcessTable
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The GNU parallel recipe for a list of hosts (scripts/parallel/), with this machine as the
# host; skipped (exit 77) without GNU parallel.
add_test(NAME Parallel.ShardsOnAListOfHostsMergedGiveTheOneProcessTable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_bench_test.sh $<TARGET_FILE:fdit>
          ${FDIT_TEST_TMPDIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Parallel.ShardsOnAListOfHostsMergedGiveTheOneProcessTable
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)
