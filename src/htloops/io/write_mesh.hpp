// Writing triangle meshes: PLY (binary, with optional per-face label and colour), OFF,
// OBJ and STL (binary). The caller writes the bytes (e.g. atomically).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

struct MeshAttributes {
  std::string label_name = "feature";         // PLY face property (int), e.g. -1 = none
  std::vector<std::int32_t> label;            // per triangle
  std::vector<std::array<std::uint8_t, 3>> rgb;  // per triangle: PLY red green blue
  // Per vertex: PLY vertex red green blue (Blender and MeshLab show vertex colours by
  // default; many viewers ignore face colours).
  std::vector<std::array<std::uint8_t, 3>> vertex_rgb;
};

// The file contents for `extension` ("ply", "off", "obj", "stl"; case-insensitive, a
// leading dot allowed). Attributes (those whose size matches the mesh) are written to PLY only. Throws Error(Output) for
// other extensions.
std::string encode_mesh(const TriangleMesh& mesh, const std::string& extension,
                        const MeshAttributes* attributes = nullptr);

// The extension of a path, lower case, without the dot ("" if none).
std::string extension_of(const std::string& path);

}  // namespace htloops
