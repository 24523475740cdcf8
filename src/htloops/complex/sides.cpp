// Inside / outside labels of the tets of a volume complex, from adjacency alone.
#include <algorithm>

#include "htloops/core/errors.hpp"
#include "htloops/complex/surface_lookup.hpp"
#include "htloops/complex/volume_complex.hpp"

namespace htloops {

void label_sides(VolumeComplex& k, const std::vector<Triangle>& triangles,
                 const std::string& name) {
  const Index nt = static_cast<Index>(k.tets.size());
  const Index n = k.num_surface_vertices;
  if (k.neighbors.size() != k.tets.size())
    throw Error(ErrorKind::Internal, name + ": volume complex without tet neighbours");
  const SurfaceTriangleLookup lookup(triangles, n);

  // Every surface triangle must be exactly one interior face of K. Each face is looked up
  // once, from its smaller tet, and marked in both tets.
  std::vector<Index> found(triangles.size(), 0);
  k.surface_faces.assign(nt, 0);
  for (Index t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i) {
      const Index u = k.neighbors[t][i];
      if (u != -1 && u < t) continue;
      const Index s = lookup.find(face_of_tet(k.tets[t], i));
      if (s < 0) continue;
      if (u == -1)
        throw Error(ErrorKind::Internal, name + ": a surface triangle lies on the box hull");
      ++found[s];
      k.surface_faces[t] |= static_cast<std::uint8_t>(1u << i);
      int j = 0;
      while (j < 4 && k.neighbors[u][j] != t) ++j;
      if (j == 4) throw Error(ErrorKind::Internal, name + ": tet neighbours are not symmetric");
      k.surface_faces[u] |= static_cast<std::uint8_t>(1u << j);
    }
  Index missing = 0, first = -1;
  for (size_t s = 0; s < found.size(); ++s)
    if (found[s] != 1 && missing++ == 0) first = static_cast<Index>(s);
  if (missing > 0) {
    const Triangle& f = triangles[first];
    throw Error(ErrorKind::VolumeFailed,
                name + ": " + std::to_string(missing) +
                    " surface triangle(s) are not faces of the tetrahedralization, first at "
                    "vertices " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                    std::to_string(f[2]));
  }

  // Flood from a hull tet (outside); crossing a surface triangle flips the side.
  k.inside.assign(nt, -1);
  Index seed = -1;
  for (Index t = 0; t < nt && seed < 0; ++t)
    for (int i = 0; i < 4; ++i)
      if (k.neighbors[t][i] == -1) seed = t;
  if (seed < 0) throw Error(ErrorKind::Internal, name + ": volume complex has no hull");
  std::vector<Index> queue{seed};
  k.inside[seed] = 0;
  for (size_t q = 0; q < queue.size(); ++q) {
    const Index t = queue[q];
    for (int i = 0; i < 4; ++i) {
      const Index u = k.neighbors[t][i];
      if (u == -1) {
        if (k.inside[t] != 0)
          throw Error(ErrorKind::Internal, name + ": a tet on the box hull is labelled inside");
        continue;
      }
      const bool crossing = (k.surface_faces[t] >> i) & 1;
      const std::int8_t side = static_cast<std::int8_t>(k.inside[t] ^ (crossing ? 1 : 0));
      if (k.inside[u] == -1) {
        k.inside[u] = side;
        queue.push_back(u);
      } else if (k.inside[u] != side) {
        throw Error(ErrorKind::Internal,
                    name + ": inside/outside labels are inconsistent (the surface does not "
                           "separate the box into two sides)");
      }
    }
  }
  if (static_cast<Index>(queue.size()) != nt)
    throw Error(ErrorKind::Internal, name + ": the tets of the volume complex are not connected");
}

}  // namespace htloops
