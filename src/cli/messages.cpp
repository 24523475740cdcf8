#include "cli/messages.hpp"

#include <iostream>
#include <mutex>
#include <vector>

namespace cli_messages {

namespace {

std::mutex mutex;
bool quiet_run = false;
std::vector<std::string> held;

}  // namespace

std::string one_line(const std::string& message) {
  std::string out;
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

void set_quiet(bool quiet) {
  std::lock_guard<std::mutex> lock(mutex);
  quiet_run = quiet;
}

void progress(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex);
  if (!quiet_run) std::cerr << "htloops: " << one_line(message) << '\n';
}

void warning(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex);
  const std::string line = "htloops: warning: " + one_line(message);
  if (quiet_run) held.push_back(line);
  else std::cerr << line << '\n';
}

void print_held_warnings() {
  std::lock_guard<std::mutex> lock(mutex);
  for (const std::string& line : held) std::cerr << line << '\n';
  held.clear();
}

}  // namespace cli_messages
