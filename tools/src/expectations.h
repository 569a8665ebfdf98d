// The conformance expectations file: one test per line, "path<TAB>mesa<TAB>vgpu", where a
// result is pass, fail, skip, warn, crash or timeout.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace vgpu::tools {

struct Expectation {
  std::string mesa, vgpu;
};

struct Expectations {
  std::vector<std::string> order;  // paths in file order
  std::map<std::string, Expectation> byPath;
  // The expected result for a backend ("mesa" or "vgpu"), or "" when the test is not listed.
  std::string expected(const std::string& path, const std::string& backend) const;
};

// Reads the file; false with *error (naming the line) when it is malformed or unreadable.
bool readExpectations(const std::string& path, Expectations* out, std::string* error);
bool writeExpectations(const std::string& path, const Expectations& e, std::string* error);

// The test paths of a list: the first column of each line, without comments or blank lines.
bool readTestList(const std::string& path, std::vector<std::string>* out, std::string* error);

// One test of a run: its result and the result the expectations give it ("" when they give none).
struct TestRun {
  std::string path, result, expected, output;
  double seconds = 0;
};

// How a result stands against its expectation.
enum class Verdict {
  AsExpected,
  Unlisted,    // no expected result for this backend (missing from the file, or "-")
  Regressed,   // expected to pass, did not
  Changed,     // expected to fail, skip, warn, crash or time out, and did something else
  NewlyPassed  // passes where the expectations say it does not
};
Verdict verdictOf(const std::string& expected, const std::string& result);

// Prints every run whose verdict is not AsExpected, grouped by verdict, and returns their number:
// the gate fails on any of them.
size_t reportDifferences(const std::vector<TestRun>& runs, const std::string& backend, std::ostream& out);

}  // namespace vgpu::tools
