# Sources of this folder, added to fdit_core.
set(FDIT_NN_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/kd_tree.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/metric.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/point_blocks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/point_index.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gnat_index.cpp
)
target_sources(fdit_core PRIVATE ${FDIT_NN_SOURCES})
# The index is exact against Metric::squaredDistance only if both evaluate the same
# operations; a fused multiply-add on one side and not the other (-march with FMA) breaks that.
set_source_files_properties(${FDIT_NN_SOURCES} TARGET_DIRECTORY fdit_core
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
