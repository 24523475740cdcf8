// What a picture shows: the surface, its loops and its features, each with a colour.
// Shared by the PNG renderer (render_image) and the HTML viewer (viewer_html).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "htloops/topology/loop_set.hpp"
#include "htloops/mesh/surface.hpp"

namespace htloops {

using Rgb = std::array<float, 3>;  // linear 0..1 components, as written to the image

struct PictureLoop {
  LoopKind kind = LoopKind::Handle;
  Index component = 0;
  std::vector<Index> vertices;  // closed walk of input vertex ids (last joins first)
  double length = 0;
  Rgb color{};                  // a shade of green (handles) or red (tunnels)
};

// A set of faces to colour, e.g. a handle or tunnel feature. `faces` are triangle ids of the
// (fan-triangulated) input mesh, i.e. the file's face ids when every face is a triangle.
struct PictureFeature {
  std::string kind;
  std::vector<Index> faces;
  Rgb color{};                  // blue, amber, violet, ... never green or red
};

struct Picture {
  std::vector<PictureLoop> loops;
  std::vector<PictureFeature> features;
};

// The loops of a computation, coloured (see assign_colors).
Picture picture_from_loops(const Surface& surface, const LoopSet& loops);

// Reads loops (and, if present, "features") from a report written by `htloops loops --json`:
//   "loops":    [{"kind": "handle"|"tunnel", "component", "vertices": [ids], "length"}, ...]
//   "features": [{"kind": "...", "faces": [triangle ids]}, ...]            (optional)
// Checks that the report fits `surface`: vertex ids in range, consecutive ids (and the last
// and the first) joined by a mesh edge, face ids in range; throws Error(Malformed) naming
// `name` and the first offending loop or feature otherwise. A missing "length" is computed.
Picture picture_from_report(const nlohmann::json& report, const Surface& surface,
                            const std::string& name);

// Reads and parses the report file at `path` (Unreadable if it cannot be read, Malformed
// if it is not JSON or not a report), then as picture_from_report.
Picture read_picture_report(const std::string& path, const Surface& surface);

// Gives every loop a shade of its kind's colour and every feature a colour of its own, so
// that loops whose bounding boxes touch get different shades where the palette allows.
void assign_colors(const Surface& surface, Picture& picture);

// The palettes: handle shades are green (g the largest component by far), tunnel shades
// red (r the largest), feature colours neither; the surface is a light neutral grey.
const std::vector<Rgb>& handle_palette();
const std::vector<Rgb>& tunnel_palette();
const std::vector<Rgb>& feature_palette();
Rgb surface_color();

}  // namespace htloops
