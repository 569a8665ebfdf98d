// vgpu compare's verdict on two given images: 0 within the probe tolerance, 1 beyond it. The
// numbers it prints are worked out by hand below.
#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "vgpu/tools.h"

namespace vgpu {
namespace {

const float kTolerance[4] = {0.01f, 0.01f, 0.01f, 0.01f};  // piglit's default: ceil(2.55) = 3 per byte

int compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, std::string* report) {
  std::ostringstream out;
  int status = compareImages(a, b, 4, 2, kTolerance, CompareOptions{}, out);
  *report = out.str();
  return status;
}

TEST(Compare, IdenticalImagesAgree) {
  std::vector<uint8_t> a(4 * 2 * 4, 128);
  std::string report;
  EXPECT_EQ(compare(a, a, &report), 0) << report;
  EXPECT_NE(report.find("differing pixels: 0 of 8"), std::string::npos) << report;
  EXPECT_NE(report.find("PSNR: inf dB (identical)"), std::string::npos) << report;
}

TEST(Compare, ADifferenceWithinTheToleranceAgrees) {
  std::vector<uint8_t> a(4 * 2 * 4, 0), b = a;
  b[5 * 4 + 0] = 3;  // pixel 5's red, 3 away: within ceil(0.01 * 255) = 3
  std::string report;
  EXPECT_EQ(compare(a, b, &report), 0) << report;
  EXPECT_NE(report.find("max channel difference: 3 (r 3, g 0, b 0, a 0)"), std::string::npos) << report;
  EXPECT_NE(report.find("differing pixels: 1 of 8 (12.500%), 0 beyond the tolerance (3 3 3 3)/255"),
            std::string::npos)
      << report;
  // MSE = 3^2 / (8 pixels * 4 channels) = 0.28125; PSNR = 10 log10(255^2 / 0.28125) = 53.64 dB.
  EXPECT_NE(report.find("PSNR: 53.64 dB"), std::string::npos) << report;
  EXPECT_NE(report.find("the images agree within the tolerance"), std::string::npos) << report;
}

TEST(Compare, TwoDifferentImagesExitOne) {
  std::vector<uint8_t> a(4 * 2 * 4, 0), b = a;
  b[5 * 4 + 0] = 3;
  b[2 * 4 + 1] = 4;  // pixel 2's green, 4 away: beyond
  std::string report;
  EXPECT_EQ(compare(a, b, &report), 1) << report;
  EXPECT_NE(report.find("max channel difference: 4 (r 3, g 4, b 0, a 0)"), std::string::npos) << report;
  EXPECT_NE(report.find("differing pixels: 2 of 8 (25.000%), 1 beyond the tolerance"), std::string::npos) << report;
  // MSE = (9 + 16) / 32; PSNR = 10 log10(65025 * 32 / 25) = 49.20 dB.
  EXPECT_NE(report.find("PSNR: 49.20 dB"), std::string::npos) << report;
  EXPECT_NE(report.find("the images differ beyond the tolerance"), std::string::npos) << report;
  // Alpha counts as much as colour.
  std::vector<uint8_t> c = a;
  c[7 * 4 + 3] = 255;
  EXPECT_EQ(compare(a, c, &report), 1) << report;
}

TEST(Compare, ImagesOfTheWrongSizeAreAnError) {
  std::vector<uint8_t> a(4 * 2 * 4, 0), b(4 * 1 * 4, 0);
  std::string report;
  EXPECT_EQ(compare(a, b, &report), 2) << report;
  EXPECT_NE(report.find("not both 4x2 RGBA"), std::string::npos) << report;
}

}  // namespace
}  // namespace vgpu
