// Views and cameras of the pictures: a view direction from a name or a vector, and a
// perspective camera that frames the whole surface in the image.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

using Mat4 = std::array<float, 16>;  // column-major, as OpenGL takes it

// `spec` is a named view or a vector "X,Y,Z": the direction from the surface towards the
// camera. Names: +x -x +y -y +z -z, front (+z), back (-z), right (+x), left (-x), top (+y),
// bottom (-y), iso (+x+y+z). "auto" is not a direction (see RenderOptions): it returns
// {0,0,0}. Throws Error(Usage) on anything else, or on a zero vector.
Point parse_view(const std::string& spec);

// Returns the list of names parse_view accepts, for --help.
std::string view_names();

struct Camera {
  Point eye{}, target{}, up{};
  double fov_y_degrees = 30;
  double near_plane = 0.1, far_plane = 10;
  double world_per_pixel = 0;  // size of one pixel at the distance of the target
  Mat4 view{}, projection{};
};

// A perspective camera looking along -direction at the points, up as close to +y as the
// direction allows (+z when looking along y), placed so that every point lies in the
// image of width x height pixels with a small margin.
Camera frame_points(const std::vector<Point>& points, const Point& direction, int width,
                    int height);

}  // namespace htloops
