# The fuzz targets: one harness a parser of a file a user gives fdit (fuzz/README.md).
# FDIT_FUZZ (clang): libFuzzer programs, with AddressSanitizer, UndefinedBehaviorSanitizer and
# coverage on every library (scripts/fuzz.sh fuzzes one open-ended, scripts/fuzz-regress.sh
# replays and mutates the committed corpus with a fixed seed). Otherwise the same harnesses on
# a plain driver (replay_main.cpp). Either way ctest runs each harness once over its committed
# corpus (fuzz/corpus/TARGET) and every past finding (fuzz/regressions/TARGET).
add_library(fdit_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fdit_fuzz_support PUBLIC fdit::common fdit_warnings)
target_compile_definitions(fdit_fuzz_support PRIVATE FDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(fdit_fuzz_targets)
function(fdit_add_fuzzer target source)
  set(name fuzz_${target})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fdit_fuzz_support ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  if(FDIT_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0)  # libFuzzer: run the folders' inputs once each, mutate nothing
  else()
    target_sources(${name} PRIVATE replay_main.cpp)
    set(replay)
  endif()
  if(FDIT_BUILD_TESTS)
    # regressions/TARGET exists once the target has had a finding.
    file(GLOB findings CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
    set(corpus ${target})
    if(target STREQUAL "trace_zstd")
      set(corpus trace)  # its harness compresses trace's corpus itself
    endif()
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
    if(findings)
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    endif()
    add_test(NAME FuzzReplay.${target} COMMAND ${name} ${replay} ${inputs}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(FuzzReplay.${target} PROPERTIES
      ENVIRONMENT "TMPDIR=${PROJECT_BINARY_DIR}/test-tmp" TIMEOUT 600)
  endif()
  set(fdit_fuzz_targets ${fdit_fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

fdit_add_fuzzer(scene fuzz_scene.cpp fdit::scene)
fdit_add_fuzzer(robot fuzz_robot.cpp fdit::scene)
fdit_add_fuzzer(trace fuzz_trace.cpp fdit::trace)
fdit_add_fuzzer(trace_zstd fuzz_trace.cpp fdit::trace zstd::libzstd_shared)
target_compile_definitions(fuzz_trace_zstd PRIVATE FDIT_FUZZ_COMPRESS)
fdit_add_fuzzer(index fuzz_index.cpp fdit::trace)
# Its traces (fuzz/index-traces/) are read from the checkout.
target_compile_definitions(fuzz_index PRIVATE FDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fdit_add_fuzzer(campaign fuzz_campaign.cpp fdit::bench)
if(FDIT_VIZ)  # gallery recipes belong to the drawing side
  fdit_add_fuzzer(recipe fuzz_recipe.cpp fdit::viz_gallery)
endif()

add_custom_target(fuzzers DEPENDS ${fdit_fuzz_targets})
