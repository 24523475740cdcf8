// gen_knotty_solid: writes the surfaces of tools/knotty_solid.hpp, on which the DLS engine
// must refuse (issue 5, item 6): Figure 4 of the DLS paper (a box with a knotted tunnel,
// genus 1, and the knotty cup, genus 2) and Bing's house with two rooms, thickened (house,
// a 3-ball: genus 0; house-handle, the same with a solid handle outside: genus 1; and the
// control house-slit, a slit in the middle floor: a solid torus, genus 1, whose medial axis
// collapses to a graph).
//
// usage: gen_knotty_solid tunnel|cup|house|house-handle|house-slit H OUT.{off,ply}
//   H: grid spacing (tube radius 0.35; the tunnel has 42.6k faces at H = 0.2, the cup
//   49.8k at H = 0.22; the house's walls are 0.4 thick; faces grow as 1/H^2).
// Prints one line: faces, vertices, components, genus from the Euler characteristic.
// Exits 1 when that is not one component of the expected genus, 2 on usage.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "htloops/io/write_mesh.hpp"
#include "htloops/util/union_find.hpp"
#include "knotty_solid.hpp"

using htloops::Index;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: gen_knotty_solid tunnel|cup|house|house-handle|house-slit H OUT.{off,ply}\n";
    return 2;
  }
  const std::string shape = argv[1], out = argv[3];
  const double h = std::atof(argv[2]);
  const bool house = shape == "house" || shape == "house-handle" || shape == "house-slit";
  if ((shape != "tunnel" && shape != "cup" && !house) || !(h > 0.02 && h < 1)) {
    std::cerr << "gen_knotty_solid: SHAPE is tunnel, cup, house, house-handle or house-slit, H in (0.02, 1)\n";
    return 2;
  }
  using htloops::knotty::House;
  const bool cup = shape == "cup";
  const House which = shape == "house-handle" ? House::Handle
                      : shape == "house-slit" ? House::Slit
                                              : House::Plain;
  const htloops::TriangleMesh mesh = house ? htloops::knotty::make_house(which, h)
                                           : htloops::knotty::make_knotty_solid(cup, h);
  const Index nv = static_cast<Index>(mesh.vertices.size());
  htloops::UnionFind uf(nv);
  for (const auto& t : mesh.triangles) {
    uf.unite(t[0], t[1]);
    uf.unite(t[1], t[2]);
  }
  Index components = 0;
  for (Index v = 0; v < nv; ++v) components += uf.find(v) == v ? 1 : 0;
  // Euler characteristic of a closed surface: V - E + F with E = 3F / 2.
  const std::int64_t f = static_cast<std::int64_t>(mesh.triangles.size());
  const std::int64_t chi = nv - 3 * f / 2 + f;
  const std::int64_t genus = (2 - chi) / 2;
  const std::int64_t want = house ? (which == House::Plain ? 0 : 1) : (cup ? 2 : 1);
  std::ofstream(out, std::ios::binary) << htloops::encode_mesh(mesh, htloops::extension_of(out));
  std::cout << out << ": " << f << " faces, " << nv << " vertices, " << components
            << " component(s), genus " << genus << " (chi " << chi << ")"
            << (components == 1 && genus == want ? "" : " (NOT the shape's)") << '\n';
  return components == 1 && genus == want ? 0 : 1;
}
