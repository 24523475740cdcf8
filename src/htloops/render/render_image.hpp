// Headless pictures: the shaded surface with its loops as tubes, rendered by Mesa's OpenGL
// through EGL without a display (the surfaceless platform; llvmpipe when there is no GPU).
#pragma once

#include <array>
#include <string>
#include <optional>

#include "htloops/render/image.hpp"
#include "htloops/render/picture.hpp"

namespace htloops {

using Rgba = std::array<float, 4>;

struct RenderOptions {
  int width = 1200, height = 900;
  Point view_direction{0, 0, 0};  // from the surface towards the camera; zero: best_view
  Rgba background{1, 1, 1, 1};
  // Tube diameter in pixels (> 0); empty: max(3, min(w, h) / 170).
  std::optional<double> tube_pixels;
  bool show_hidden = true;        // loops behind the surface show through it, faintly
};

// The image: the surface in light grey (features in their colours), loops as tubes in
// their colours over it, every loop visible: the parts hidden behind the surface are
// drawn thinner and blended over it at 45% (unless !show_hidden). The camera frames the
// whole surface.
// Throws Error(Output) if no OpenGL context can be made, Error(Usage) for a size outside
// 1..8192.
Image render_picture(const Surface& surface, const Picture& picture,
                     const RenderOptions& options = {});

// The direction, of the 8 towards a cube's corners (iso, +x+y+z, first), from which the most loops are seen in front (not through the surface),
// then the largest sum over loops of the square root of their visible pixels (every loop
// a little rather than a few in full); iso when there are no loops.
Point best_view(const Surface& surface, const Picture& picture);

// "white", "black", "grey", "transparent", "#rrggbb" or "#rrggbbaa"; Error(Usage) else.
Rgba parse_color(const std::string& spec);

// "WxH", each 1..8192; Error(Usage) else.
std::array<int, 2> parse_size(const std::string& spec);

}  // namespace htloops
