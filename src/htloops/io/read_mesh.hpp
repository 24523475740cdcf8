// Reading triangle meshes: OFF (ascii and binary, either byte order), OBJ, PLY (ascii and
// binary) and STL (ascii and binary).
#pragma once

#include <string>

#include "htloops/core/types.hpp"

namespace htloops {

// Reads the mesh file at `path`; the format is chosen by the extension, case-insensitive:
// .off .obj .ply .stl.
//
// Vertex ids are the file's vertex order, so that they match any other reader of the file
// (the referee in ../shared/tools reads the same files). Polygons are fan-triangulated around
// their first vertex: (p0,p1,p2), (p0,p2,p3), ... STL corners with identical coordinates are
// welded into one vertex (ids in order of first appearance; +0 and -0 count as identical).
// Every field of TriangleMesh is filled: source_face / source_line map each triangle back to
// its face record (0-based) and that record's 1-based line (0 for binary files).
//
// Throws htloops::Error with a one-line message `<path>:<line>: <what>` (or `<path>: <what>`):
//   Unreadable       file missing, not readable, a directory, unknown extension
//   Empty            empty file, or no faces
//   Malformed        syntax error, truncated file, bad header, face with < 3 vertices
//   IndexOutOfRange  a face refers to a vertex that does not exist
//   NonFinite        NaN or infinite coordinate
TriangleMesh read_mesh(const std::string& path);

// Parses in-memory file contents. `format_ext` is an extension such as "off", ".PLY" or "stl";
// `name_for_messages` takes the place of the path in error messages.
TriangleMesh read_mesh_from_string(const std::string& data, const std::string& format_ext,
                                   const std::string& name_for_messages);

}  // namespace htloops
