// The viewer script, embedded at build time from viewer/dist/viewer.js (see the
// add_custom_command in CMakeLists.txt and viewer/embed.cmake); its own translation unit
// so that the 600 kB array is compiled only when the bundle changes.
#include "htloops/render/viewer_html.hpp"
#include "htloops/viewer_bundle.inc"

namespace htloops {

std::string_view viewer_script() {
  return {reinterpret_cast<const char*>(kViewerJs), kViewerJs_size};
}

}  // namespace htloops
