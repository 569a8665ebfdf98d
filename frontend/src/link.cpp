// GL 2.1 linking rules between a vertex and a fragment shader.
#include <regex>

#include "passes.h"

namespace vgpu::frontend {

int declarationLine(const std::vector<Source>& sources, const std::string& name, std::string* file) {
  const std::regex decl("\\b(varying|attribute|uniform|in|out)\\b[^;]*\\b" + name + "\\b");
  for (const Source& s : sources) {
    int line = s.firstLine;
    size_t start = 0;
    while (start <= s.text.size()) {
      size_t end = s.text.find('\n', start);
      if (end == std::string::npos) end = s.text.size();
      if (std::regex_search(s.text.begin() + long(start), s.text.begin() + long(end), decl)) {
        *file = s.name;
        return line;
      }
      ++line;
      start = end + 1;
    }
  }
  *file = sources.empty() ? "" : sources[0].name;
  return 0;
}

namespace {

std::string where(const Shader& sh, const std::string& name) {
  std::string file;
  int line = declarationLine(sh.sources, name, &file);
  std::string s = std::string(stageName(sh.stage)) + " shader";
  if (!file.empty()) s += " (" + file + (line ? ":" + std::to_string(line) : "") + ")";
  return s;
}

Diagnostic linkError(const Shader& at, const std::string& name, std::string message) {
  Diagnostic d;
  d.kind = Diagnostic::Kind::Error;
  d.line = declarationLine(at.sources, name, &d.file);
  d.message = std::move(message);
  return d;
}

std::string describe(const Type& t, int arraySize) {
  return t.glsl() + (arraySize != 1 ? "[" + (arraySize ? std::to_string(arraySize) : std::string()) + "]" : "");
}

}  // namespace

LinkResult link(const Shader* vs, const Shader* fs) {
  LinkResult r;
  if (vs && !vs->es && vs->version < 140) {
    bool position = false;
    for (const std::string& b : vs->iface.builtinsWritten) position = position || b == "gl_Position";
    if (!position) {
      Diagnostic d;
      d.kind = Diagnostic::Kind::Error;
      d.file = vs->sources.empty() ? "" : vs->sources[0].name;
      d.message = "the vertex shader does not write gl_Position";
      r.diagnostics.push_back(d);
    }
  }
  if (vs && fs) {
    for (const Variable& in : fs->iface.inputs) {
      if (in.builtin || !in.read) continue;
      const Variable* out = nullptr;
      for (const Variable& o : vs->iface.outputs)
        if (o.name == in.name) out = &o;
      // Mesa's rule for GLSL before 1.30: a varying the fragment stage reads must be written
      // (statically assigned) by the vertex stage, not only declared there.
      if (!out || !out->written) {
        r.diagnostics.push_back(linkError(*fs, in.name,
                                          "varying '" + in.name + "' is read by the " + where(*fs, in.name) +
                                              " but " + (out ? "not written" : "not declared") + " by the " +
                                              where(*vs, in.name)));
        continue;
      }
      bool sizesKnown = in.arraySize != 0 && out->arraySize != 0;
      if (out->type != in.type || (sizesKnown && out->arraySize != in.arraySize)) {
        r.diagnostics.push_back(linkError(
            *fs, in.name,
            "varying '" + in.name + "' is " + describe(in.type, in.arraySize) + " in the " + where(*fs, in.name) +
                " but " + describe(out->type, out->arraySize) + " in the " + where(*vs, in.name)));
      }
    }
    for (const Uniform& a : vs->iface.uniforms) {
      if (a.builtin) continue;
      for (const Uniform& b : fs->iface.uniforms) {
        if (a.name != b.name) continue;
        if (a.type != b.type || a.arraySize != b.arraySize) {
          r.diagnostics.push_back(linkError(
              *fs, b.variable,
              "uniform '" + a.name + "' is " + describe(a.type, a.arraySize) + " in the " + where(*vs, a.variable) +
                  " but " + describe(b.type, b.arraySize) + " in the " + where(*fs, b.variable)));
        }
      }
    }
  }
  return r;
}

}  // namespace vgpu::frontend
