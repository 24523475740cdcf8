#include "htloops/io/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "htloops/core/errors.hpp"

namespace htloops {

namespace {

// "" when `path` is a regular file, else why it cannot be read.
std::string why_not_regular(const std::string& path, const std::string& what) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT ? "no such file" : std::string(std::strerror(errno));
  if (S_ISREG(st.st_mode)) return "";
  const char* kind = S_ISDIR(st.st_mode)                          ? "a folder"
                     : S_ISFIFO(st.st_mode)                       ? "a FIFO"
                     : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                     : S_ISSOCK(st.st_mode)                       ? "a socket"
                                                                  : "not a regular file";
  return std::string("is ") + kind + ", not " + what + " (inputs must be regular files)";
}

}  // namespace

void require_regular_input(const std::string& path, const std::string& what) {
  const std::string why = why_not_regular(path, what);
  if (!why.empty()) throw Error(ErrorKind::Unreadable, path + ": cannot read: " + why);
}

void require_regular_data_file(const std::string& header, const std::string& data_file) {
  const std::string why = why_not_regular(data_file, "a data file");
  if (!why.empty())
    throw Error(ErrorKind::Unreadable, header + ": data file " + data_file + ": cannot read: " + why);
}

}  // namespace htloops
