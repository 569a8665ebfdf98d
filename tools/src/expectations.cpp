#include "expectations.h"

#include <fstream>
#include <ostream>
#include <sstream>

namespace vgpu::tools {
namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, '\t')) f.push_back(x);
  return f;
}

bool validResult(const std::string& r) {
  return r == "pass" || r == "fail" || r == "skip" || r == "warn" || r == "crash" || r == "timeout" || r == "-";
}

}  // namespace

std::string Expectations::expected(const std::string& path, const std::string& backend) const {
  auto it = byPath.find(path);
  if (it == byPath.end()) return "";
  const std::string& r = backend == "mesa" ? it->second.mesa : it->second.vgpu;
  return r == "-" ? "" : r;
}

bool readExpectations(const std::string& path, Expectations* out, std::string* error) {
  std::ifstream f(path);
  if (!f) {
    *error = path + ": cannot read the expectations file";
    return false;
  }
  *out = Expectations{};
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    auto fields = splitTabs(line);
    if (fields.size() != 3 || !validResult(fields[1]) || !validResult(fields[2])) {
      *error = path + ":" + std::to_string(n) + ": error: expected 'path<TAB>mesa result<TAB>vgpu result', got '" +
               line + "'";
      return false;
    }
    if (!out->byPath.count(fields[0])) out->order.push_back(fields[0]);
    out->byPath[fields[0]] = {fields[1], fields[2]};
  }
  return true;
}

bool writeExpectations(const std::string& path, const Expectations& e, std::string* error) {
  std::ofstream f(path);
  if (!f) {
    *error = path + ": cannot write the expectations file";
    return false;
  }
  f << "# path\tmesa\tvgpu\n";
  f << "# Expected result of each piglit test (paths relative to piglit's directory) on each backend.\n";
  f << "# The mesa column comes from Mesa's own shader_runner (scripts/mesa-expectations.sh);\n";
  f << "# the vgpu column from 'vgpu conformance --update-expectations'.\n";
  for (const std::string& p : e.order) {
    const Expectation& x = e.byPath.at(p);
    f << p << '\t' << (x.mesa.empty() ? "-" : x.mesa) << '\t' << (x.vgpu.empty() ? "-" : x.vgpu) << '\n';
  }
  if (!f.flush()) {
    *error = path + ": cannot write the expectations file";
    return false;
  }
  return true;
}

bool readTestList(const std::string& path, std::vector<std::string>* out, std::string* error) {
  std::ifstream f(path);
  if (!f) {
    *error = path + ": cannot read the test list";
    return false;
  }
  out->clear();
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    out->push_back(line.substr(0, line.find('\t')));
  }
  return true;
}

Verdict verdictOf(const std::string& expected, const std::string& result) {
  if (expected.empty()) return Verdict::Unlisted;
  if (expected == result) return Verdict::AsExpected;
  if (expected == "pass") return Verdict::Regressed;
  if (result == "pass") return Verdict::NewlyPassed;
  return Verdict::Changed;
}

size_t reportDifferences(const std::vector<TestRun>& runs, const std::string& backend, std::ostream& out) {
  struct Group {
    Verdict verdict;
    const char* heading;
  };
  const Group groups[] = {
      {Verdict::Regressed, "expected to pass did not"},
      {Verdict::Changed, "changed from their expected result"},
      {Verdict::NewlyPassed, "pass that the expectations say do not"},
      {Verdict::Unlisted, "have no expected result for this backend"},
  };
  size_t total = 0;
  for (const Group& g : groups) {
    std::vector<const TestRun*> in;
    for (const TestRun& r : runs)
      if (verdictOf(r.expected, r.result) == g.verdict) in.push_back(&r);
    if (in.empty()) continue;
    out << "\n" << in.size() << (in.size() == 1 ? " test " : " tests ") << g.heading << " (on " << backend << "):\n";
    for (const TestRun* r : in)
      out << "  " << r->result << "  " << r->path << "  (expected " << (r->expected.empty() ? "-" : r->expected) << ")\n";
    total += in.size();
  }
  if (total)
    out << "\n" << total << (total == 1 ? " test differs" : " tests differ")
        << " from the expectations: fix the change, or accept it with --update-expectations\n";
  return total;
}

}  // namespace vgpu::tools
