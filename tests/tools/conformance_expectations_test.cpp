#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "expectations.h"

namespace vgpu::tools {
namespace {

TEST(Expectations, ReadWriteRoundTrip) {
  const std::string path = ::testing::TempDir() + "vgpu_expectations_test.tsv";
  std::ofstream(path) << "# path\tmesa\tvgpu\na.shader_test\tpass\tfail\nb.shader_test\tcrash\t-\n";
  Expectations e;
  std::string err;
  ASSERT_TRUE(readExpectations(path, &e, &err)) << err;
  ASSERT_EQ(e.order.size(), 2u);
  EXPECT_EQ(e.expected("a.shader_test", "mesa"), "pass");
  EXPECT_EQ(e.expected("a.shader_test", "vgpu"), "fail");
  EXPECT_EQ(e.expected("b.shader_test", "vgpu"), "");
  EXPECT_EQ(e.expected("c.shader_test", "vgpu"), "");
  e.byPath["b.shader_test"].vgpu = "pass";
  ASSERT_TRUE(writeExpectations(path, e, &err)) << err;
  Expectations again;
  ASSERT_TRUE(readExpectations(path, &again, &err)) << err;
  EXPECT_EQ(again.expected("b.shader_test", "vgpu"), "pass");
  std::remove(path.c_str());
}

TEST(Expectations, MalformedLineNamesItsNumber) {
  const std::string path = ::testing::TempDir() + "vgpu_expectations_bad.tsv";
  std::ofstream(path) << "# header\na.shader_test\tpass\tpass\nb.shader_test\tgreat\tpass\n";
  Expectations e;
  std::string err;
  EXPECT_FALSE(readExpectations(path, &e, &err));
  EXPECT_NE(err.find(":3: error"), std::string::npos) << err;
  std::remove(path.c_str());
}

TEST(Expectations, TheProjectFileCoversTheCorpus) {
  Expectations e;
  std::string err;
  ASSERT_TRUE(readExpectations(std::string(VGPU_TEST_SOURCE_DIR) + "/conformance/expectations.tsv", &e, &err)) << err;
  EXPECT_EQ(e.order.size(), 2927u);
  size_t mesaPass = 0;
  for (auto& p : e.order) mesaPass += e.expected(p, "mesa") == "pass";
  EXPECT_EQ(mesaPass, 2922u);
}

}  // namespace
}  // namespace vgpu::tools
