// RGBA images and PNG files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace htloops {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, top row first
  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
};

// PNG bytes of the image (8-bit RGBA, or RGB when every pixel is opaque).
std::string encode_png(const Image& image);

// Decodes PNG bytes into 8-bit RGBA; throws Error(Malformed) naming `name` if they are
// not a PNG image.
Image decode_png(const std::string& bytes, const std::string& name);

// Writes the image atomically (see write_file_atomically); Error(Output) if it cannot.
void write_png(const std::string& path, const Image& image);

// Reads a PNG file: Error(Unreadable) if it cannot be read, Malformed if not a PNG.
Image read_png(const std::string& path);

}  // namespace htloops
