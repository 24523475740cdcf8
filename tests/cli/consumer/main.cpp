// Prints "genus G loops N handles H tunnels T" for a mesh file, through the installed facade.
#include <htloops/htloops.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer MESH\n";
    return 2;
  }
  try {
    htloops::LoopsOptions options;
    options.name = argv[1];
    const htloops::LoopsResult r = htloops::compute_loops(htloops::read_mesh(argv[1]), options);
    int genus = 0, handles = 0, tunnels = 0;
    for (const htloops::ComponentInfo& c : r.components) genus += c.genus;
    for (const htloops::Loop& l : r.loops) (l.kind == htloops::LoopKind::Handle ? handles : tunnels)++;
    std::cout << "version " << htloops::version() << " genus " << genus << " loops " << r.loops.size()
              << " handles " << handles << " tunnels " << tunnels << '\n';
  } catch (const htloops::Error& e) {
    std::cerr << e.what() << '\n';
    return e.exit_code();
  }
  return 0;
}
