#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>

#include "dependencies.h"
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

// The project's expectations list exactly the corpus (the default run is the expectations' own
// list, so a test missing from them would never run), every test has a result for both backends,
// and the mesa column is the one the corpus list records for llvmpipe.
TEST(Expectations, TheProjectFileCoversTheCorpus) {
  Expectations e;
  std::string err;
  ASSERT_TRUE(readExpectations(std::string(VGPU_TEST_SOURCE_DIR) + "/conformance/expectations.tsv", &e, &err)) << err;
  const std::string corpusPath = std::string(VGPU_TEST_SOURCE_DIR) + "/../shared/conformance/piglit-legacy-glsl.tsv";
  std::ifstream corpus(corpusPath);
  if (!corpus) VGPU_MISSING_DEPENDENCY("the corpus list " << corpusPath << " is not readable");
  std::map<std::string, std::string> llvmpipe;
  std::vector<std::string> order;
  std::string line;
  while (std::getline(corpus, line)) {
    if (line.empty() || line[0] == '#') continue;
    size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    order.push_back(line.substr(0, tab));
    llvmpipe[order.back()] = line.substr(tab + 1);
  }
  ASSERT_GT(order.size(), 2000u);
  // The shader_test files are the corpus list's; the compiler tests (.vert/.frag, piglit's
  // glslparser tests, which that list does not hold) follow them, 1,678 for GLSL 1.10/1.20.
  auto isParser = [](const std::string& p) {
    return p.size() > 5 && (p.compare(p.size() - 5, 5, ".vert") == 0 || p.compare(p.size() - 5, 5, ".frag") == 0);
  };
  std::vector<std::string> shaderTests;
  size_t parser = 0, mesaParserPass = 0;
  for (const std::string& p : e.order) {
    if (!isParser(p)) {
      shaderTests.push_back(p);
      continue;
    }
    ++parser;
    mesaParserPass += e.expected(p, "mesa") == "pass";
    EXPECT_NE(e.expected(p, "vgpu"), "") << p << " has no expected vgpu result";
  }
  EXPECT_EQ(parser, 1678u);
  EXPECT_EQ(mesaParserPass, 1677u);
  EXPECT_EQ(shaderTests, order) << "the expectations list other tests, or in another order, than " << corpusPath;
  for (const std::string& p : order) {
    auto it = e.byPath.find(p);
    if (it == e.byPath.end()) {
      ADD_FAILURE() << p << " is in the corpus but not in the expectations";
      continue;
    }
    EXPECT_EQ(it->second.mesa, llvmpipe[p]) << p;
    EXPECT_NE(e.expected(p, "vgpu"), "") << p << " has no expected vgpu result";
  }
  for (const std::string& p : shaderTests)
    EXPECT_TRUE(llvmpipe.count(p)) << p << " is in the expectations but not in the corpus";
}

}  // namespace
}  // namespace vgpu::tools
