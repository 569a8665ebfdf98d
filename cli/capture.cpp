// vgpu capture -o FILE.trace -- PROG ARGS...
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "vgpu/trace.h"

namespace vgpu::cli {
namespace fs = std::filesystem;

int capture(int argc, char** argv) {
  const char* usage =
      "usage: vgpu capture -o FILE.trace -- PROGRAM [ARGS...]\n"
      "  Runs an OSMesa (or libGL) program on vgpu's GL library and writes every GL and OSMesa call it\n"
      "  makes, with its arguments and results, to FILE.trace in apitrace's format (apitrace dump,\n"
      "  vgpu replay and vgpu compare read it). Exit status: the program's, or 2 when it cannot run.\n";
  int split = argc;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--") {
      split = i;
      break;
    }
  std::string output;
  Args args("capture", split, argv, usage);
  while (args.next()) {
    if (args.help()) return 0;
    if (args.value("-o", &output) || args.value("--output", &output)) continue;
    args.unknown();
  }
  if (args.failed()) return 2;
  if (output.empty() || split + 1 >= argc) return args.usageError();

  // The libraries beside this executable: build/lib/ in a build tree, PREFIX/lib/vgpu/ installed.
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path libDir;
  for (fs::path dir : {exe.parent_path() / "lib", exe.parent_path().parent_path() / "lib" / "vgpu"})
    if (fs::exists(dir / "libOSMesa.so.8") && fs::exists(dir / "capture" / "libOSMesa.so.8")) {
      libDir = dir;
      break;
    }
  if (libDir.empty()) {
    std::cerr << "vgpu capture: vgpu's libOSMesa.so.8 and its capturing copy are not beside " << exe.string()
              << " (lib/ or ../lib/vgpu/)\n";
    return 2;
  }
  fs::path trace = fs::absolute(output);
  std::string path = (libDir / "capture").string();
  if (const char* old = getenv("LD_LIBRARY_PATH"); old && *old) path += std::string(":") + old;
  setenv("LD_LIBRARY_PATH", path.c_str(), 1);
  setenv("VGPU_CAPTURE_FILE", trace.c_str(), 1);
  setenv("VGPU_CAPTURE_LIBRARY", (libDir / "libOSMesa.so.8").c_str(), 1);
  fs::remove(trace, ec);

  pid_t pid = fork();
  if (pid < 0) {
    std::cerr << "vgpu capture: fork failed\n";
    return 2;
  }
  if (pid == 0) {
    execvp(argv[split + 1], argv + split + 1);
    std::cerr << "vgpu capture: cannot run " << argv[split + 1] << ": " << strerror(errno) << "\n";
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  if (WIFEXITED(status) && code == 127 && !fs::exists(trace)) return 2;

  trace::Reader reader;
  if (!reader.open(trace.string())) {
    std::cerr << "vgpu capture: the program wrote no trace (does it call OSMesa or GL?): " << reader.error() << "\n";
    return code ? code : 2;
  }
  trace::Call c;
  unsigned calls = 0;
  while (reader.next(c)) ++calls;
  if (!reader.error().empty()) std::cerr << reader.error() << "\n";
  std::cout << "wrote " << output << ": " << calls << " calls\n";
  if (!WIFEXITED(status)) std::cerr << "vgpu capture: the program died of signal " << WTERMSIG(status) << "\n";
  return code;
}

}  // namespace vgpu::cli
