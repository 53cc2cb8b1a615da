# What `fdit render` is asked (RenderRequest), its option values as text, drawing a request
# from a trace, and the HTML page that steps through a request's frames. The web inspector only
# reads requests and shows them as command lines: it leaves out the drawing into files
# (render_trace.cpp, PNG and PDF through Cairo).
set(sources html_stepper.cpp option_text.cpp render_arguments.cpp render_request.cpp)
if(NOT FDIT_WEB)
  list(APPEND sources render_trace.cpp)
endif()
fdit_add_library(viz_render FOLDER fdit/viz/render SOURCES ${sources}
  PUBLIC fdit::common fdit::viz_replay fdit::viz_slice
  PRIVATE fdit::viz_common)
