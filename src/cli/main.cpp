// htloops: handle and tunnel loops of closed surfaces. The CLI parses options, calls the
// library, prints; errors are one line `htloops: ...` with the error class's exit code.
// Each subcommand lives in its own file (cli/*_command.cpp) and registers itself here.
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/messages.hpp"
#include "htloops/core/errors.hpp"
#include "htloops/report/report.hpp"

namespace {

// A large surface faults in gigabytes, 4 KB at a time: at a million faces about a million
// page faults, several seconds of system time on a virtual machine (TetGen's child and the
// complex, skeleton and matrices that follow). glibc backs its heap with transparent huge
// pages when its tunable glibc.malloc.hugetlb=1 says so (THP mode "madvise", Debian's
// default); tunables are read at start-up only, so the CLI executes itself once more with
// it set. The results are the same; HTLOOPS_NO_HUGE_PAGES=1 turns this off. A tunable the
// user set already is left as it is; if the exec fails, the run goes on without.
constexpr const char* kHugeTunable = "glibc.malloc.hugetlb=";

std::string glibc_tunables() {
  const char* given = std::getenv("GLIBC_TUNABLES");
  return given ? given : "";
}

void use_huge_pages(char** argv) {
  const char* off = std::getenv("HTLOOPS_NO_HUGE_PAGES");
  if (off && *off && std::string(off) != "0") return;
  std::string tunables = glibc_tunables();
  if (tunables.find(kHugeTunable) != std::string::npos) return;
  tunables += (tunables.empty() ? "" : ":") + std::string(kHugeTunable) + "1";
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
}

// CLI11 says "The following arguments were not expected: x.json --jsn" for a mistyped
// `--jsn x.json`: name the unknown option instead, and where to look.
// "htloops loops": the command whose --help a mistake on this command line points at.
std::string help_command(const CLI::App& app) {
  std::string where = "htloops";
  for (const CLI::App* sub : app.get_subcommands())
    if (sub->parsed()) where += " " + sub->get_name();
  return where;
}

std::string unexpected_arguments(const CLI::App& app) {
  const std::string where = help_command(app);
  const std::vector<std::string> extras = app.remaining(true);
  for (const std::string& arg : extras)
    if (arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) ||
                                             arg[1] == '.'))
      return "unknown option " + arg + " (see " + where + " --help)";
  std::string list;
  for (const std::string& arg : extras) list += (list.empty() ? "" : " ") + arg;
  return "unexpected argument" + std::string(extras.size() == 1 ? " " : "s ") + list + " (see " +
         where + " --help)";
}

}  // namespace

bool huge_pages_in_use() {
  const std::string tunables = glibc_tunables();
  const size_t at = tunables.find(kHugeTunable);
  return at != std::string::npos &&
         tunables.compare(at, std::string(kHugeTunable).size() + 1,
                          std::string(kHugeTunable) + "0") != 0;
}

int main(int argc, char** argv) {
  use_huge_pages(argv);
  CLI::App app{"htloops: handle and tunnel loops of closed triangle meshes"};
  app.require_subcommand(1);
  app.footer("Every option of a subcommand, with its default and range: htloops SUBCOMMAND --help\n"
             "(all of them beside their Python keywords: docs/options.md)");
  app.set_version_flag("--version", std::string("htloops ") + htloops::version());
  // Every option's default in --help (subcommands copy these defaults when added).
  app.option_defaults()->always_capture_default();
  const std::vector<Command> commands = {
      add_loops_command(app),
      add_classify_command(app),
      add_features_command(app),
      add_simplify_command(app),
      add_render_command(app),
      add_view_command(app),
      add_repair_command(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError&) {
    std::cerr << "htloops: " << cli_messages::one_line(unexpected_arguments(app)) << '\n';
    return static_cast<int>(htloops::ErrorKind::Usage);
  } catch (const CLI::ParseError& e) {
    // One line and the usage exit code, like every other bad input; the help to read is
    // the subcommand's own when one was named.
    std::cerr << "htloops: " << cli_messages::one_line(e.what()) << " (see " << help_command(app)
              << " --help)\n";
    return static_cast<int>(htloops::ErrorKind::Usage);
  }
  try {
    for (const Command& c : commands)
      if (c.app->parsed()) {
        const int code = c.run();
        if (code == 0) cli_messages::print_held_warnings();
        return code;
      }
  } catch (const htloops::Error& e) {
    std::cerr << "htloops: " << cli_messages::one_line(e.what()) << '\n';
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "htloops: out of memory\n";
    return static_cast<int>(htloops::ErrorKind::Internal);
  } catch (const std::exception& e) {
    std::cerr << "htloops: internal error: " << cli_messages::one_line(e.what()) << '\n';
    return static_cast<int>(htloops::ErrorKind::Internal);
  }
  return 0;
}
