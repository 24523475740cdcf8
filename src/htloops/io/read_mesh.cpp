#include "htloops/io/read_mesh.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include "htloops/core/errors.hpp"
#include "htloops/io/input_file.hpp"
#include "htloops/io/parse_util.hpp"

namespace htloops {

namespace {

using io_detail::fail;

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

// "off" for "dir/x.OFF"; "" when the file name has no dot.
std::string extension_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = file.find_last_of('.');
  if (dot == std::string::npos) return "";
  return lower(file.substr(dot + 1));
}

bool known_format(const std::string& ext) {
  return ext == "off" || ext == "obj" || ext == "ply" || ext == "stl";
}

[[noreturn]] void unknown_format(const std::string& ext, const std::string& name) {
  fail(ErrorKind::Unreadable, name, 0,
       (ext.empty() ? std::string("no file extension") : "unknown mesh format '." + ext + "'") +
           " (use .off, .obj, .ply or .stl)");
}

std::filesystem::file_status check_exists(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    fail(ErrorKind::Unreadable, path, 0, "cannot open file: no such file");
  }
  if (std::filesystem::is_directory(status)) {
    fail(ErrorKind::Unreadable, path, 0, "cannot read: is a directory, not a mesh file");
  }
  require_regular_input(path, "a mesh file");
  return status;
}

// The bytes of a file. Regular files are mapped (MAP_POPULATE): no copy and no zero-filled
// buffer, which matters where page faults are expensive (the 20 MB teapot reads ~60 ms
// faster in our sandbox VM). Anything else (empty /proc files, failed mmap) is read with
// fread; FIFOs and devices are refused before (require_regular_input).
class FileContents {
 public:
  FileContents(const std::string& path, const std::filesystem::file_status& status) {
#if defined(__unix__) || defined(__APPLE__)
    if (std::filesystem::is_regular_file(status) && try_map(path)) return;
#else
    (void)status;
#endif
    read(path);
  }
  FileContents(const FileContents&) = delete;
  FileContents& operator=(const FileContents&) = delete;
  ~FileContents() {
#if defined(__unix__) || defined(__APPLE__)
    if (mapped_ != nullptr) ::munmap(mapped_, mapped_size_);
#endif
  }

  std::string_view view() const {
    if (mapped_ != nullptr) return {static_cast<const char*>(mapped_), mapped_size_};
    return buffer_;
  }

 private:
#if defined(__unix__) || defined(__APPLE__)
  bool try_map(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return false;  // read() reports the reason
    struct stat st {};
    bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0;
    if (ok) {
      int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
      flags |= MAP_POPULATE;
#endif
      const auto size = static_cast<std::size_t>(st.st_size);
      void* p = ::mmap(nullptr, size, PROT_READ, flags, fd, 0);
      ok = p != MAP_FAILED;
      if (ok) {
        mapped_ = p;
        mapped_size_ = size;
      }
    }
    ::close(fd);
    return ok;
  }
#endif

  void read(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         &std::fclose);
    if (!file) {
      fail(ErrorKind::Unreadable, path, 0,
           std::string("cannot open file: ") + std::strerror(errno));
    }
    char chunk[1 << 16];
    for (;;) {
      const std::size_t got = std::fread(chunk, 1, sizeof chunk, file.get());
      buffer_.append(chunk, got);
      if (got < sizeof chunk) {
        if (std::ferror(file.get())) {
          fail(ErrorKind::Unreadable, path, 0,
               std::string("cannot read file: ") + std::strerror(errno));
        }
        break;
      }
    }
  }

  void* mapped_ = nullptr;
  std::size_t mapped_size_ = 0;
  std::string buffer_;
};

TriangleMesh parse(std::string_view data, std::string ext, const std::string& name) {
  ext = lower(ext);
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  if (!known_format(ext)) unknown_format(ext, name);
  // A UTF-8 byte order mark some editors put at the start of text files.
  if ((ext == "off" || ext == "obj") && data.substr(0, 3) == "\xEF\xBB\xBF") {
    data.remove_prefix(3);
  }
  if (io_detail::is_blank(data)) fail(ErrorKind::Empty, name, 0, "empty file");
  if (ext == "off") return io_detail::read_off(data, name);
  if (ext == "obj") return io_detail::read_obj(data, name);
  if (ext == "ply") return io_detail::read_ply(data, name);
  return io_detail::read_stl(data, name);
}

}  // namespace

TriangleMesh read_mesh_from_string(const std::string& data, const std::string& format_ext,
                                   const std::string& name_for_messages) {
  return parse(data, format_ext, name_for_messages);
}

TriangleMesh read_mesh(const std::string& path) {
  const auto status = check_exists(path);
  const std::string ext = extension_of(path);
  if (!known_format(ext)) unknown_format(ext, path);
  const FileContents contents(path, status);
  return parse(contents.view(), ext, path);
}

}  // namespace htloops
