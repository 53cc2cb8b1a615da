# FDIT_SANITIZE: the whole build with AddressSanitizer and UndefinedBehaviorSanitizer
# (scripts/sanitize.sh). FDIT_FUZZ: the same, plus libFuzzer's coverage instrumentation on
# every library, for the targets in fuzz/ (scripts/fuzz.sh); libFuzzer comes with clang only.
# Flags go on every target of ours, so a library and its fuzzer see one another's allocations.
if(FDIT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FDIT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, as scripts/fuzz.sh does")
endif()
if(FDIT_SANITIZE OR FDIT_FUZZ)
  set(fdit_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  if(FDIT_FUZZ)
    list(APPEND fdit_sanitizers -fsanitize=fuzzer-no-link)
  endif()
  # Line tables are all a report's stack needs (file:line), and they compile and link in a
  # fraction of the time of full debug information.
  add_compile_options(${fdit_sanitizers} -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
