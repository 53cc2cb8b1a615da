#pragma once

// The size of a 3D view and the checks on it, apart from OSMesa (../osmesa) so that a program
// that only checks a size (the gallery, in fdit-draw) links no OpenGL.

#include <string>

namespace fdit::viz {

struct ViewSize {
  int width = 1024;
  int height = 768;
  int supersample = 2;  // renders width*s x height*s and averages s x s blocks (anti-aliasing)
};

// "1024x768": WIDTHxHEIGHT, each 16..8192 (supersample left at its default). Throws
// std::invalid_argument saying what was expected; callers add where the text came from.
ViewSize parseViewSize(const std::string& text);

// Throws std::invalid_argument when the view, supersampled, is more than OSMesa draws (16384
// px a side) or than the image memory limit allows (FDIT_MAX_IMAGE_BYTES): what render()
// checks first, and what a command checks before it reads anything.
void checkViewBudget(const ViewSize& size);

}  // namespace fdit::viz
