// Reads a PNG with libpng, apart from vgpu's own writer, so a test can check what a command wrote.
#pragma once

#include <png.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace vgpu::testing {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // top row first
  const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// False when the file is not a readable PNG.
inline bool readPng(const std::string& path, Image* out) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_RGBA;
  out->width = int(img.width);
  out->height = int(img.height);
  out->rgba.resize(PNG_IMAGE_SIZE(img));
  bool ok = png_image_finish_read(&img, nullptr, out->rgba.data(), 0, nullptr) != 0;
  png_image_free(&img);
  return ok;
}

}  // namespace vgpu::testing
