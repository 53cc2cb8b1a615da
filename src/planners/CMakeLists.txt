# Sources of this folder, added to fdit_core.
target_sources(fdit_core PRIVATE
  baselines.cpp
  registry.cpp
)
