// vgpu compile [-c] FILE [FILE...] [--stage vert|frag] [-o OUT.spv] [--dis] [--bytecode]
#include <vgpu/frontend.h>
#include <vgpu/vm.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"

namespace vgpu::cli {

namespace fe = vgpu::frontend;

namespace {

const char* kUsage =
    "usage: vgpu compile [-c] FILE [FILE...] [--stage vert|frag] [-o OUT.spv] [--dis] [--bytecode] [--version N]\n"
    "  Compiles GLSL (1.10 by default, 1.20, ES 1.00, 1.30) to validated SPIR-V and prints the\n"
    "  interface. Files of one stage are compilation units of that stage; a vertex and a fragment\n"
    "  stage are also linked. The stage comes from the extension (.vert .vs .frag .fs) or --stage.\n"
    "  -c           compile each file as a unit on its own without linking (as glCompileShader and\n"
    "               cc -c): a unit may lack main() or call functions other units define\n"
    "  -o OUT.spv   write the SPIR-V binary (one stage only)\n"
    "  --dis        print the SPIR-V disassembly\n"
    "  --bytecode   print the VM's lowered bytecode: handler names, operands, source lines\n"
    "  --version N  the #version assumed by sources that have none (default 110)\n";

bool endsWith(const std::string& s, const char* suffix) {
  size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

bool readFile(const std::string& path, std::string* text) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  *text = ss.str();
  return !f.bad();
}

void printInterface(const fe::Shader& sh, std::ostream& out) {
  auto varList = [&](const char* title, const std::vector<fe::Variable>& vars) {
    if (vars.empty()) return;
    out << "  " << title << ":\n";
    for (const fe::Variable& v : vars) {
      out << "    " << (v.flat ? "flat " : "") << v.type.glsl() << " " << v.name;
      if (v.arraySize != 1) out << "[" << (v.arraySize ? std::to_string(v.arraySize) : "") << "]";
      if (!v.variableId) out << "  (declared, unused)";
      out << "\n";
    }
  };
  bool vs = sh.stage == fe::Stage::Vertex;
  varList(vs ? "attributes" : "varyings in", sh.iface.inputs);
  varList(vs ? "varyings out" : "outputs", sh.iface.outputs);
  bool anyUser = false;
  for (const fe::Uniform& u : sh.iface.uniforms) anyUser = anyUser || !u.builtin;
  if (anyUser) {
    out << "  uniforms:\n";
    for (const fe::Uniform& u : sh.iface.uniforms) {
      if (u.builtin) continue;
      std::string name = u.name;
      if (u.arraySize > 1 && name.size() > 3 && name.compare(name.size() - 3, 3, "[0]") == 0)
        name = name.substr(0, name.size() - 3) + "[" + std::to_string(u.arraySize) + "]";
      out << "    " << u.type.glsl() << " " << name;
      if (!u.initializer.empty()) {
        out << "  = {";
        for (size_t i = 0; i < u.initializer.size(); ++i) out << (i ? ", " : "") << u.initializer[i];
        out << "}";
      }
      out << "\n";
    }
  }
  if (!sh.iface.builtinsRead.empty()) {
    out << "  built-in state read:";
    for (const std::string& b : sh.iface.builtinsRead) out << " " << b;
    out << "\n";
  }
  if (!sh.iface.builtinsWritten.empty()) {
    out << "  built-ins written:";
    for (const std::string& b : sh.iface.builtinsWritten) out << " " << b;
    out << "\n";
  }
  if (sh.iface.usesDiscard) out << "  uses discard\n";
}

// -c: every file is checked alone, as glCompileShader checks one shader object.
int compileUnits(const std::vector<fe::Source> (&units)[2], fe::Options options) {
  options.compileOnly = true;
  bool failed = false;
  for (int s = 0; s < 2; ++s)
    for (const fe::Source& unit : units[s]) {
      fe::CompileResult r = fe::compile(fe::Stage(s), {unit}, options);
      for (const fe::Diagnostic& d : r.diagnostics) std::cerr << d.str() << "\n";
      if (!r.ok()) {
        failed = true;
        continue;
      }
      std::cout << unit.name << ": " << fe::stageName(fe::Stage(s)) << " shader unit, GLSL " << r.shader->version
                << (r.shader->es ? " es" : "") << ", compiled (not linked)\n";
    }
  return failed ? 1 : 0;
}

}  // namespace

int compile(int argc, char** argv) {
  std::vector<std::string> files;
  std::string stageArg, outPath;
  bool dis = false, bytecode = false, compileOnly = false;
  int version = 110;
  Args args("compile", argc, argv, kUsage);
  while (args.next()) {
    if (args.help()) return 0;
    if (args.value("--stage", &stageArg) || args.value("-o", &outPath) || args.integer("--version", 100, &version))
      continue;
    if (args.is("--dis")) dis = true;
    else if (args.is("--bytecode")) bytecode = true;
    else if (args.is("-c")) compileOnly = true;
    else if (args.operand()) files.push_back(args.arg());
    else args.unknown();
  }
  if (args.failed()) return 2;
  if (files.empty()) return args.usageError();
  if (!stageArg.empty() && stageArg != "vert" && stageArg != "frag") {
    std::fprintf(stderr, "vgpu compile: --stage takes 'vert' or 'frag', not '%s'\n", stageArg.c_str());
    return 2;
  }
  std::vector<fe::Source> units[2];
  for (const std::string& f : files) {
    fe::Stage stage;
    if (!stageArg.empty()) stage = stageArg == "vert" ? fe::Stage::Vertex : fe::Stage::Fragment;
    else if (endsWith(f, ".vert") || endsWith(f, ".vs")) stage = fe::Stage::Vertex;
    else if (endsWith(f, ".frag") || endsWith(f, ".fs")) stage = fe::Stage::Fragment;
    else {
      std::fprintf(stderr, "%s: error: cannot tell the stage from the extension; use --stage vert|frag\n", f.c_str());
      return 1;
    }
    fe::Source src;
    src.name = f;
    if (!readFile(f, &src.text)) {
      std::fprintf(stderr, "%s: error: cannot read file: %s\n", f.c_str(), std::strerror(errno));
      return 1;
    }
    units[int(stage)].push_back(std::move(src));
  }
  if (compileOnly && (dis || bytecode || !outPath.empty())) {
    std::fprintf(stderr, "vgpu compile: -c makes no SPIR-V (a unit becomes a module when linked); drop %s\n",
                 dis ? "--dis" : bytecode ? "--bytecode" : "-o");
    return 2;
  }
  fe::Options options;
  options.defaultVersion = version;
  if (compileOnly) return compileUnits(units, options);
  int stages = !units[0].empty() + !units[1].empty();
  if (!outPath.empty() && stages != 1) {
    std::fprintf(stderr, "vgpu compile: -o writes one stage's SPIR-V, but %d stages were given\n", stages);
    return 2;
  }
  std::shared_ptr<const fe::Shader> shaders[2];
  bool failed = false;
  for (int s = 0; s < 2; ++s) {
    if (units[s].empty()) continue;
    fe::CompileResult r = fe::compile(fe::Stage(s), units[s], options);
    for (const fe::Diagnostic& d : r.diagnostics) std::cerr << d.str() << "\n";
    if (!r.ok()) {
      failed = true;
      continue;
    }
    shaders[s] = r.shader;
    const fe::Shader& sh = *r.shader;
    std::cout << units[s][0].name;
    for (size_t k = 1; k < units[s].size(); ++k) std::cout << " + " << units[s][k].name;
    std::cout << ": " << fe::stageName(sh.stage) << " shader, GLSL " << sh.version << (sh.es ? " es" : "") << ", "
              << sh.spirv.size() << " words of valid SPIR-V\n";
    printInterface(sh, std::cout);
    if (dis) std::cout << fe::disassemble(sh.spirv);
    if (bytecode) {
      // The frontend validated the module already.
      vgpu::vm::LoadResult lr = vgpu::vm::Program::load(sh.spirv, {.validate = false});
      if (!lr.ok()) {
        std::fprintf(stderr, "%s: %s\n", units[s][0].name.c_str(), lr.error.c_str());
        failed = true;
        continue;
      }
      std::cout << vgpu::vm::formatBytecode(*lr.program);
    }
    if (!outPath.empty()) {
      std::ofstream o(outPath, std::ios::binary);
      o.write(reinterpret_cast<const char*>(sh.spirv.data()), std::streamsize(sh.spirv.size() * 4));
      if (!o) {
        std::fprintf(stderr, "%s: error: cannot write: %s\n", outPath.c_str(), std::strerror(errno));
        return 1;
      }
    }
  }
  if (failed) return 1;
  if (shaders[0] && shaders[1]) {
    fe::LinkResult lr = fe::link(shaders[0].get(), shaders[1].get());
    for (const fe::Diagnostic& d : lr.diagnostics) std::cerr << d.str() << "\n";
    if (!lr.ok()) return 1;
    std::cout << "link: ok\n";
  }
  return 0;
}

}  // namespace vgpu::cli
