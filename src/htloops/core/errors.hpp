// Typed errors: the library throws, the CLI prints one line and exits with exit_code().
#pragma once

#include <stdexcept>
#include <string>

namespace htloops {

// Every class of bad input has its own exit code, so that scripts can tell them apart.
enum class ErrorKind : int {
  Usage = 2,             // wrong command line (CLI11 also uses 2 here... see cli)
  Unreadable = 3,        // file missing, not readable, unknown format
  Malformed = 4,         // syntax error, truncated file, bad header, wrong counts
  IndexOutOfRange = 5,   // a face refers to a vertex that does not exist
  NonFinite = 6,         // NaN or infinite coordinate
  Empty = 7,             // no faces
  Boundary = 8,          // not closed
  NonManifold = 9,       // an edge on more than two faces, or a pinched vertex
  NonOrientable = 10,    // a component cannot be oriented
  CoincidentVertices = 11,
  DegenerateFaces = 12,  // zero-area or duplicate faces, repeated vertex in a face
  SelfIntersection = 13,
  VolumeFailed = 14,     // no volume complex could be built (tetgen failure)
  Output = 15,           // an output file could not be written
  Internal = 16,         // an internal consistency check failed: a bug
  NotGraphRetractable = 17,  // the DLS engine found no core graphs it can certify
};

const char* error_kind_name(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
};

}  // namespace htloops
