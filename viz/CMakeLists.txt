# fdit_viz: everything that draws (added with the renderers).
