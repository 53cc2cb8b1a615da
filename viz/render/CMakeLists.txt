# Sources of this folder, added to fdit_viz: what `fdit render` is asked (RenderRequest), its
# option values as text, drawing a request from a trace, and the HTML page that steps through
# a request's frames.
target_sources(fdit_viz PRIVATE
  html_stepper.cpp
  option_text.cpp
  render_request.cpp
)
