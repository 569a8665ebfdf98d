// vgpu exec [--print-path] -- PROGRAM [ARGS...]: runs an OpenGL program on vgpu's libOSMesa.so.8
// and libGL.so.1, found next to this executable (build/lib/ in a build tree, ../lib/vgpu/ once
// installed), by putting their directory first on LD_LIBRARY_PATH.
#include <limits.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"

namespace vgpu::cli {

namespace {

std::string executableDir() {
  char path[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  path[n] = 0;
  std::string p(path);
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

// The directory that holds vgpu's libOSMesa.so.8, or "" when there is none.
std::string libraryDir() {
  const std::string dir = executableDir();
  for (const std::string& candidate : {dir + "/lib", dir + "/../lib/vgpu"}) {
    if (access((candidate + "/libOSMesa.so.8").c_str(), R_OK) == 0) {
      char real[PATH_MAX];
      return realpath(candidate.c_str(), real) ? std::string(real) : candidate;
    }
  }
  return "";
}

}  // namespace

int exec(int argc, char** argv) {
  const char* usage =
      "usage: vgpu exec [--print-path] -- PROGRAM [ARGS...]\n"
      "  Runs PROGRAM with vgpu's libOSMesa.so.8 and libGL.so.1 first on LD_LIBRARY_PATH, so a\n"
      "  program built against Mesa's OSMesa (or one using libGL through GLU) renders on vgpu.\n"
      "  --print-path prints that library directory instead. Exit status: PROGRAM's, or 2 when\n"
      "  it cannot be started.\n";
  int i = 1;
  bool printPath = false;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      ++i;
      break;
    }
    if (a == "-h" || a == "--help") return std::fputs(usage, stdout), 0;
    if (a == "--print-path") {
      printPath = true;
      continue;
    }
    if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "vgpu exec: unknown option '%s'\n%s", a.c_str(), usage);
      return 2;
    }
    break;  // the program, without "--"
  }
  const std::string lib = libraryDir();
  if (lib.empty()) {
    std::fprintf(stderr, "vgpu exec: no libOSMesa.so.8 next to %s (looked in lib/ and ../lib/vgpu/)\n",
                 executableDir().c_str());
    return 2;
  }
  if (printPath) return std::printf("%s\n", lib.c_str()), 0;
  if (i >= argc) {
    std::fputs(usage, stderr);
    return 2;
  }
  const char* old = std::getenv("LD_LIBRARY_PATH");
  const std::string path = old && *old ? lib + ":" + old : lib;
  setenv("LD_LIBRARY_PATH", path.c_str(), 1);
  execvp(argv[i], argv + i);
  std::fprintf(stderr, "vgpu exec: cannot run %s: %s\n", argv[i], std::strerror(errno));
  return 2;
}

}  // namespace vgpu::cli
