# Sources of this folder, added to fdit_viz.
