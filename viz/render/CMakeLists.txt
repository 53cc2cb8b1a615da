# Sources of this folder, added to fdit_viz: what `fdit render` is asked (RenderRequest), its
# option values as text, and drawing a request from a trace.
target_sources(fdit_viz PRIVATE
  option_text.cpp
  render_request.cpp
)
