# One interface target carries the project's warning flags, so third-party headers
# (included as SYSTEM) stay quiet while our own code is held to -Wall -Wextra -Wpedantic.
add_library(fdit_warnings INTERFACE)
target_compile_options(fdit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FDIT_WERROR)
  target_compile_options(fdit_warnings INTERFACE -Werror)
endif()
