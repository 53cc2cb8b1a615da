# Test suites of the executables (fdit_add_test: ../CMakeLists.txt).
# Each runs `fdit` (and `fdit-inspect` when it is built) as a user does and checks what it
# printed and wrote.
fdit_add_test(fdit_test_apps
  SOURCES test_cli.cpp test_bench_cli.cpp test_trace_cli.cpp test_render_cli.cpp
          test_gallery_cli.cpp
          test_render3d_cli.cpp test_inspect_cli.cpp test_hardening_cli.cpp test_outputs_cli.cpp test_limits_cli.cpp
          test_browser_pages.cpp
  LIBS fdit::bench fdit::trace fdit::scene fdit::viz_gallery fdit::viz_inspector fdit_test_support
       fdit_test_support_viz nlohmann_json::nlohmann_json)
add_dependencies(fdit_test_apps fdit)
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
