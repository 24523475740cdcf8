// The interactive viewer: one self-contained HTML file (three.js bundled in, the mesh and
// its loops inlined as base64 arrays) that opens offline in any browser.
#pragma once

#include <string>
#include <string_view>

#include "htloops/render/picture.hpp"

namespace htloops {

struct ViewerOptions {
  std::string title;  // shown in the page's title and panel, e.g. the mesh's file name
};

// The HTML page. Its data (JSON in <script id="htloops-data" type="application/json">):
//   positions      base64 little-endian float32, 3 per input vertex, minus `offset`
//   offset         [x, y, z], the bounding box centre taken out of the positions
//   triangles      base64 uint32, 3 per triangle (input vertex ids)
//   loops          [{kind, component, length, color "#rrggbb", start, count}], the walk of
//                  loop i being loop_vertices[start .. start + count)
//   loop_vertices  base64 int32
//   features       [{kind, color, start, count}] into feature_faces (base64 int32)
//   surface_color, bbox_diagonal, tube_radius, title
// and then the viewer script (viewer/dist/viewer.js, built from viewer/src).
std::string make_viewer_html(const Surface& surface, const Picture& picture,
                             const ViewerOptions& options = {});

// The bundled viewer script as it is embedded in the binary.
std::string_view viewer_script();

}  // namespace htloops
