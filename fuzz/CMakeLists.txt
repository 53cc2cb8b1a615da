# libFuzzer targets (FDIT_FUZZ=ON, clang only): every parser of a user's file, built with
# AddressSanitizer and UndefinedBehaviorSanitizer. scripts/fuzz.sh TARGET SECONDS builds one
# in build-fuzz/ and runs it on a seed corpus from the shipped files.
add_library(fdit_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fdit_fuzz_support PUBLIC fdit::common fdit_warnings)
target_compile_definitions(fdit_fuzz_support PRIVATE FDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(fdit_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fdit_fuzz_support ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

fdit_add_fuzzer(fuzz_scene fuzz_scene.cpp fdit::scene)
fdit_add_fuzzer(fuzz_trace fuzz_trace.cpp fdit::trace)
fdit_add_fuzzer(fuzz_trace_zstd fuzz_trace.cpp fdit::trace zstd::libzstd_shared)
target_compile_definitions(fuzz_trace_zstd PRIVATE FDIT_FUZZ_COMPRESS)
fdit_add_fuzzer(fuzz_campaign fuzz_campaign.cpp fdit::bench)
add_custom_target(fuzzers DEPENDS fuzz_scene fuzz_trace fuzz_trace_zstd fuzz_campaign)
if(FDIT_VIZ)  # gallery recipes belong to the drawing side
  fdit_add_fuzzer(fuzz_recipe fuzz_recipe.cpp fdit::viz_gallery)
  add_dependencies(fuzzers fuzz_recipe)
endif()
