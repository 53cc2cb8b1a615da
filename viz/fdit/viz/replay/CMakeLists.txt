fdit_add_library(viz_replay FOLDER fdit/viz/replay
  SOURCES moment.cpp query_pick.cpp trace_frames.cpp
  PUBLIC fdit::scene fdit::trace fdit::viz_slice
  PRIVATE fdit::common fdit::robot)
