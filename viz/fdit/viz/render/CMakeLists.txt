# What `fdit render` is asked (RenderRequest), its option values as text, drawing a request
# from a trace, and the HTML page that steps through a request's frames.
fdit_add_library(viz_render FOLDER fdit/viz/render
  SOURCES html_stepper.cpp option_text.cpp render_request.cpp
  PUBLIC fdit::common fdit::viz_replay fdit::viz_slice
  PRIVATE fdit::viz_common)
