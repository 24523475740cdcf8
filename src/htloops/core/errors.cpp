#include "htloops/core/errors.hpp"

namespace htloops {

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage: return "usage";
    case ErrorKind::Unreadable: return "unreadable";
    case ErrorKind::Malformed: return "malformed";
    case ErrorKind::IndexOutOfRange: return "index-out-of-range";
    case ErrorKind::NonFinite: return "non-finite";
    case ErrorKind::Empty: return "empty";
    case ErrorKind::Boundary: return "boundary";
    case ErrorKind::NonManifold: return "non-manifold";
    case ErrorKind::NonOrientable: return "non-orientable";
    case ErrorKind::CoincidentVertices: return "coincident-vertices";
    case ErrorKind::DegenerateFaces: return "degenerate-faces";
    case ErrorKind::SelfIntersection: return "self-intersection";
    case ErrorKind::VolumeFailed: return "volume-failed";
    case ErrorKind::Output: return "output";
    case ErrorKind::Internal: return "internal";
    case ErrorKind::NotGraphRetractable: return "not-graph-retractable";
  }
  return "unknown";
}

}  // namespace htloops
