// Running the htloops binary from a test: its exit code and what it printed on stderr.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace testing_cli {

struct CliRun {
  int code = -1;
  std::string err;
};

// `htloops ARGS` (HTLOOPS_BINARY), stdout discarded, stderr kept in `scratch`/err.
inline CliRun run_htloops(const std::string& args, const std::filesystem::path& scratch) {
  const std::string cmd = std::string(HTLOOPS_BINARY) + " " + args + " >/dev/null 2>" + (scratch / "err").string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream f(scratch / "err");
  std::stringstream s;
  s << f.rdbuf();
  r.err = s.str();
  return r;
}

}  // namespace testing_cli
