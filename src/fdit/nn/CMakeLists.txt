set(FDIT_NN_SOURCES gnat_index.cpp kd_tree.cpp metric.cpp point_blocks.cpp point_index.cpp prefilter.cpp result_sort.cpp)
fdit_add_library(nn FOLDER fdit/nn SOURCES ${FDIT_NN_SOURCES} PRIVATE fdit::common fdit_ompl)
# The index is exact against Metric::squaredDistance only if both evaluate the same
# operations; a fused multiply-add on one side and not the other (-march with FMA) breaks that.
set_source_files_properties(${FDIT_NN_SOURCES} PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The arm metric's kernel takes a square root a lane and axis; without errno to set, the
# compiler vectorises it (the result is the same correctly rounded root).
set_source_files_properties(point_index.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
