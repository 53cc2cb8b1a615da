# The trace's vocabulary: the record types a planner fills, the observer it hands them to and
# the field list both encodings walk (schema.h). Nothing of ours and nothing third-party: the
# planners link this and only this of the trace, so they cannot reach a scene, a file or a
# codec (tests/flow proves it).
fdit_add_library(trace_records FOLDER fdit/trace/records SOURCES events.cpp)
