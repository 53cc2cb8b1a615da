# Sources of this folder, added to fdit_viz: moments of a trace as SliceFrames, query pick rules.
target_sources(fdit_viz PRIVATE
  moment.cpp
  query_pick.cpp
  trace_frames.cpp
)
