// The conformance gate against fake tests: each "test" is a shell script that a fake vgpu runs in
// place of "vgpu run", so a test can report any result, exit with any status, hang or crash.
// Every change from the expected result must fail the run; --update-expectations accepts it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "expectations.h"
#include "vgpu/tools.h"

namespace vgpu {
namespace {

// A test that prints the PIGLIT: line of `result` and exits as "vgpu run" does for it.
std::string reporting(const std::string& result) {
  const int status = result == "skip" ? 77 : result == "fail" ? 1 : 0;
  return "echo 'PIGLIT: {\"result\": \"" + result + "\" }'\nexit " + std::to_string(status) + "\n";
}

class ConformanceGate : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "vgpu_gate_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::system(("rm -rf '" + dir_ + "' && mkdir -p '" + dir_ + "/root'").c_str());
    exe_ = dir_ + "/fake-vgpu";
    // Called as: fake-vgpu run ROOT/PATH --backend B; the test file is the script to run.
    std::ofstream(exe_) << "#!/bin/sh\n[ \"$1\" = run ] && [ \"$3\" = --backend ] || exit 99\nexec /bin/sh \"$2\"\n";
    chmod(exe_.c_str(), 0755);
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  void test(const std::string& name, const std::string& script) { std::ofstream(dir_ + "/root/" + name) << script; }
  // The expectations file: "path<TAB>mesa<TAB>vgpu" lines.
  void expect(const std::string& lines) { std::ofstream(dir_ + "/expectations.tsv") << "# path\tmesa\tvgpu\n" << lines; }
  void list(const std::string& lines) { std::ofstream(dir_ + "/list.tsv") << lines; }
  std::string expectationsFile() {
    std::ifstream f(dir_ + "/expectations.tsv");
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }

  int run(bool update = false, bool withList = false) {
    ConformanceOptions o;
    o.root = dir_ + "/root";
    o.expectations = dir_ + "/expectations.tsv";
    if (withList) o.list = dir_ + "/list.tsv";
    o.executable = exe_;
    o.jobs = 2;
    o.timeoutSeconds = 1;
    o.progress = 0;
    o.updateExpectations = update;
    std::ostringstream out;
    int status = runConformance(o, out);
    output_ = out.str();
    return status;
  }

  std::string dir_, exe_, output_;
};

TEST_F(ConformanceGate, EveryResultAsExpectedPasses) {
  for (const char* r : {"pass", "fail", "skip", "warn"}) test(std::string(r) + ".shader_test", reporting(r));
  expect("pass.shader_test\tpass\tpass\nfail.shader_test\tpass\tfail\nskip.shader_test\tpass\tskip\n"
         "warn.shader_test\tpass\twarn\n");
  EXPECT_EQ(run(), 0) << output_;
  EXPECT_NE(output_.find("1 passed, 1 warned, 1 failed, 1 skipped"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, PassToFailFails) {
  test("a.shader_test", reporting("fail"));
  expect("a.shader_test\tpass\tpass\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("1 test expected to pass did not (on vgpu):\n  fail  a.shader_test  (expected pass)"),
            std::string::npos)
      << output_;
}

TEST_F(ConformanceGate, WarnToFailFails) {
  test("a.shader_test", reporting("fail"));
  expect("a.shader_test\tpass\twarn\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("changed from their expected result (on vgpu):\n  fail  a.shader_test  (expected warn)"),
            std::string::npos)
      << output_;
}

TEST_F(ConformanceGate, SkipToFailFails) {
  test("a.shader_test", reporting("fail"));
  expect("a.shader_test\tpass\tskip\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("  fail  a.shader_test  (expected skip)"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, FailToTimeoutFails) {
  test("a.shader_test", "sleep 30\n");
  expect("a.shader_test\tpass\tfail\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("  timeout  a.shader_test  (expected fail)"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, FailToCrashFails) {
  test("a.shader_test", "kill -SEGV $$\n");
  expect("a.shader_test\tpass\tfail\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("  crash  a.shader_test  (expected fail)"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, TheExitStatusCountsNotOnlyThePiglitLine) {
  // "pass" on the PIGLIT: line, then exit status 1 (a sanitizer's report at exit does this).
  test("a.shader_test", "echo 'PIGLIT: {\"result\": \"pass\" }'\nexit 1\n");
  // A skip must exit 77, as "vgpu run" makes it.
  test("b.shader_test", "echo 'PIGLIT: {\"result\": \"skip\" }'\nexit 0\n");
  expect("a.shader_test\tpass\tpass\nb.shader_test\tpass\tskip\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("  crash  a.shader_test  (expected pass)"), std::string::npos) << output_;
  EXPECT_NE(output_.find("  crash  b.shader_test  (expected skip)"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, NoPiglitLineIsACrash) {
  test("a.shader_test", "echo 'no result here'\nexit 0\n");
  expect("a.shader_test\tpass\tpass\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("  crash  a.shader_test"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, ADashInTheBackendsColumnFails) {
  test("a.shader_test", reporting("pass"));
  expect("a.shader_test\tpass\t-\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("1 test have no expected result for this backend (on vgpu):\n  pass  a.shader_test  (expected -)"),
            std::string::npos)
      << output_;
}

TEST_F(ConformanceGate, ATestMissingFromTheExpectationsFails) {
  test("a.shader_test", reporting("pass"));
  test("b.shader_test", reporting("pass"));
  expect("a.shader_test\tpass\tpass\n");
  list("a.shader_test\nb.shader_test\n");
  EXPECT_EQ(run(false, true), 1) << output_;
  EXPECT_NE(output_.find("  pass  b.shader_test  (expected -)"), std::string::npos) << output_;
  EXPECT_EQ(output_.find("a.shader_test  (expected"), std::string::npos) << output_;
}

TEST_F(ConformanceGate, AnUnexpectedPassFailsUntilTheExpectationsAreUpdated) {
  test("a.shader_test", reporting("pass"));
  test("b.shader_test", reporting("fail"));
  expect("a.shader_test\tpass\tfail\nb.shader_test\tfail\tfail\n");
  EXPECT_EQ(run(), 1) << output_;
  EXPECT_NE(output_.find("1 test pass that the expectations say do not (on vgpu):\n  pass  a.shader_test  (expected fail)"),
            std::string::npos)
      << output_;
  // --update-expectations accepts the change: it writes the vgpu column and the run succeeds ...
  EXPECT_EQ(run(true), 0) << output_;
  const std::string updated = expectationsFile();
  EXPECT_NE(updated.find("a.shader_test\tpass\tpass\n"), std::string::npos) << updated;
  EXPECT_NE(updated.find("b.shader_test\tfail\tfail\n"), std::string::npos) << updated;
  // ... and the next run agrees with the file.
  EXPECT_EQ(run(), 0) << output_;
}

TEST_F(ConformanceGate, UpdatingAddsAnUnlistedTest) {
  test("a.shader_test", reporting("pass"));
  test("b.shader_test", reporting("warn"));
  expect("a.shader_test\tpass\tpass\n");
  list("a.shader_test\nb.shader_test\n");
  EXPECT_EQ(run(true, true), 0) << output_;
  EXPECT_NE(expectationsFile().find("b.shader_test\t-\twarn\n"), std::string::npos) << expectationsFile();
  EXPECT_EQ(run(false, true), 0) << output_;
}

TEST(ConformanceVerdict, EveryChangeIsADifference) {
  using tools::Verdict;
  using tools::verdictOf;
  const char* results[] = {"pass", "warn", "fail", "skip", "crash", "timeout"};
  for (const char* e : results)
    for (const char* r : results) {
      Verdict v = verdictOf(e, r);
      if (std::string(e) == r) EXPECT_EQ(v, Verdict::AsExpected) << e << " " << r;
      else if (std::string(e) == "pass") EXPECT_EQ(v, Verdict::Regressed) << e << " " << r;
      else if (std::string(r) == "pass") EXPECT_EQ(v, Verdict::NewlyPassed) << e << " " << r;
      else EXPECT_EQ(v, Verdict::Changed) << e << " " << r;
    }
  EXPECT_EQ(verdictOf("", "pass"), Verdict::Unlisted);
}

}  // namespace
}  // namespace vgpu
