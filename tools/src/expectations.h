// The conformance expectations file: one test per line, "path<TAB>mesa<TAB>vgpu", where a
// result is pass, fail, skip, warn, crash or timeout.
#pragma once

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

}  // namespace vgpu::tools
