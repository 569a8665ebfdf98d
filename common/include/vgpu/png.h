// PNG files: 8-bit RGBA images written with libpng.
// Errors: false with "path: reason" in *error; nothing is thrown.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vgpu {

// Writes 8-bit RGBA rows, top row first. False, with the reason in *error, on failure.
bool writePng(const std::string& path, int width, int height, const uint8_t* rgba, std::string* error);

// Reads any PNG as 8-bit RGBA rows, top row first. False, with the reason in *error, on failure.
bool readPng(const std::string& path, int* width, int* height, std::vector<uint8_t>* rgba, std::string* error);

}  // namespace vgpu
