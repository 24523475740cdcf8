// Writing triangle meshes: PLY (binary, with optional per-face label and colour), OFF,
// OBJ and STL (binary). The caller writes the bytes (e.g. atomically).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

struct FaceAttributes {
  std::string label_name = "feature";         // PLY face property (int), e.g. -1 = none
  std::vector<std::int32_t> label;            // per triangle
  std::vector<std::array<std::uint8_t, 3>> rgb;  // per triangle: PLY red green blue
};

// The file contents for `extension` ("ply", "off", "obj", "stl"; case-insensitive, a
// leading dot allowed). Face attributes are written to PLY only. Throws Error(Output) for
// other extensions.
std::string encode_mesh(const TriangleMesh& mesh, const std::string& extension,
                        const FaceAttributes* attributes = nullptr);

// The extension of a path, lower case, without the dot ("" if none).
std::string extension_of(const std::string& path);

}  // namespace htloops
