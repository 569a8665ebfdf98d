#include "expectations.h"

#include <fstream>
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

}  // namespace vgpu::tools
