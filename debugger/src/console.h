// The gdb-style command interpreter over a Session, with text or JSON (one object per event) output.
#pragma once

#include <ostream>
#include <string>

#include "vgpu/json.h"
#include "session.h"

namespace vgpu::debugger {

class Console {
 public:
  Console(Session& session, std::ostream& out, bool json) : s_(session), out_(out), json_(json) {}

  void banner();
  // Runs one command line; false when the user asked to quit.
  bool execute(const std::string& line);
  // --trace: every executed source line with the variables it changed.
  void trace();

 private:
  void emit(Json event);                 // JSON mode: one line per event
  void text(const std::string& line);    // a line of output (an "output" event in JSON mode)
  void error(const std::string& message);
  void reportStop(const std::string& reason);
  void printFrameLine(size_t step);
  void printValue(const std::string& expr);
  void printQuad(const std::string& expr);
  void info(const std::string& what);
  void backtrace();
  void list(const std::string& arg);
  void help();
  std::string frameName(size_t step) const;
  size_t here() const;  // the step whose values print shows

  Session& s_;
  std::ostream& out_;
  bool json_;
  int listNext_ = 0;  // where a plain `list` continues
  std::string listFile_;
  int lastFn_ = -2;   // function of the last stop (frame lines are printed when it changes)
};

}  // namespace vgpu::debugger
