// htloops: handle and tunnel loops of closed surfaces. The CLI parses options, calls the
// library, prints; errors are one line `htloops: ...` with the error class's exit code.
// Each subcommand lives in its own file (cli/*_command.cpp) and registers itself here.
#include <iostream>
#include <vector>

#include "cli/command.hpp"
#include "htloops/core/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"htloops: handle and tunnel loops of closed triangle meshes"};
  app.require_subcommand(1);
  const std::vector<Command> commands = {
      add_loops_command(app),
      add_classify_command(app),
      add_features_command(app),
      add_simplify_command(app),
      add_render_command(app),
      add_view_command(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and the usage exit code, like every other bad input.
    std::cerr << "htloops: " << e.what() << " (see htloops --help)\n";
    return static_cast<int>(htloops::ErrorKind::Usage);
  }
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) return c.run();
  } catch (const htloops::Error& e) {
    std::cerr << "htloops: " << e.what() << '\n';
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "htloops: out of memory\n";
    return static_cast<int>(htloops::ErrorKind::Internal);
  } catch (const std::exception& e) {
    std::cerr << "htloops: internal error: " << e.what() << '\n';
    return static_cast<int>(htloops::ErrorKind::Internal);
  }
  return 0;
}
