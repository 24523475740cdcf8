#include "htloops/render/image.hpp"

#include <png.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "htloops/core/errors.hpp"
#include "htloops/report/report.hpp"

namespace htloops {
namespace {

struct ReadCursor {
  const std::string* bytes;
  std::size_t at;
};

void on_png_error(png_structp png, png_const_charp message) {
  // libpng requires the error callback not to return: jump back to the setjmp of the
  // caller (no C++ object is constructed between that setjmp and libpng's calls).
  auto* why = static_cast<std::string*>(png_get_error_ptr(png));
  if (why) *why = message;
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

// Everything libpng's longjmp may cross lives here, not in locals of the setjmp caller.
struct PngWrite {
  const Image* image = nullptr;
  bool opaque = true;
  int channels = 4;
  std::vector<std::uint8_t> rows;
  std::vector<png_bytep> row_pointers;
  std::string out, why;
};

// Returns false with w.why set if libpng fails.
bool run_png_write(PngWrite& w, png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(
      png, &w.out,
      [](png_structp p, png_bytep data, png_size_t length) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(data), length);
      },
      nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w.image->width),
               static_cast<png_uint_32>(w.image->height), 8,
               w.opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, w.row_pointers.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  PngWrite w;
  w.image = &image;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) w.opaque = w.opaque && image.rgba[i] == 255;
  w.channels = w.opaque ? 3 : 4;
  const std::size_t row = static_cast<std::size_t>(image.width) * w.channels;
  w.rows.resize(row * image.height);
  for (std::size_t p = 0, n = static_cast<std::size_t>(image.width) * image.height; p < n; ++p)
    std::memcpy(&w.rows[p * w.channels], &image.rgba[4 * p], static_cast<std::size_t>(w.channels));
  for (int y = 0; y < image.height; ++y) w.row_pointers.push_back(&w.rows[static_cast<std::size_t>(y) * row]);

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.why, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw Error(ErrorKind::Internal, "cannot start the PNG encoder");
  }
  const bool ok = run_png_write(w, png, info);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw Error(ErrorKind::Internal, "PNG encoder failed: " + w.why);
  return std::move(w.out);
}

Image decode_png(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw Error(ErrorKind::Malformed, name + ": not a PNG file");
  std::string why;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &why, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ErrorKind::Internal, "cannot start the PNG decoder");
  }
  ReadCursor cursor{&bytes, 0};
  Image image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw Error(ErrorKind::Malformed, name + ": broken PNG: " + why);
  }
  png_set_read_fn(png, &cursor, [](png_structp p, png_bytep data, png_size_t length) {
    auto* c = static_cast<ReadCursor*>(png_get_io_ptr(p));
    if (c->bytes->size() - c->at < length) png_error(p, "truncated");
    std::memcpy(data, c->bytes->data() + c->at, length);
    c->at += length;
  });
  png_read_info(png, info);
  // Everything to 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(image.width) * 4)
    png_error(png, "unexpected pixel layout");
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  rows.resize(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] = &image.rgba[static_cast<std::size_t>(y) * image.width * 4];
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

void write_png(const std::string& path, const Image& image) {
  write_file_atomically(path, encode_png(image));
}

Image read_png(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  if (f) s << f.rdbuf();
  if (!f || f.bad()) throw Error(ErrorKind::Unreadable, path + ": cannot read");
  return decode_png(s.str(), path);
}

}  // namespace htloops
