// The gdb-style command interpreter over a Session, with text or JSON (one object per event) output.
// Its command table serves the console, its help, the line editor's completion and DAP's repl.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "vgpu/json.h"
#include "session.h"

namespace vgpu::debugger {

class Console;

struct Command {
  const char* name;
  std::vector<const char*> aliases;  // gdb's short forms and synonyms
  const char* usage;                 // arguments, for help
  const char* help;                  // one line
  bool forward;                      // moves forward (refused once the invocation finished)
  void (Console::*run)(const std::string& arg);
};

class Console {
 public:
  Console(Session& session, std::ostream& out, bool json);

  void banner();
  // A session on a trace's pixel: the pixel's history, which the `history` command shows.
  void setHistory(std::vector<std::string> lines, Json json) {
    historyLines_ = std::move(lines);
    historyJson_ = std::move(json);
  }
  // Runs one command line; false when the user asked to quit.
  bool execute(const std::string& line);
  // --trace: every executed source line with the variables it changed.
  void trace();

  static const std::vector<Command>& commands();
  static const Command* find(const std::string& name);  // by name or alias

 private:
  void emit(Json event);                 // JSON mode: one line per event
  void text(const std::string& line);    // a line of output (an "output" event in JSON mode)
  void error(const std::string& message);
  void reportStop(const Stop& stop);
  void printFrameLine(size_t step);
  void showDisplays();
  std::string frameName(size_t step) const;
  bool stopped(const char* what);        // the invocation stands at a line, else an error
  int repeat(const std::string& arg);    // a repeat count, -1 (with an error) when bad
  void addBreakpoint(const std::string& arg, bool temporary);

  // The commands (arguments as typed after the name).
  void cmdHelp(const std::string& arg);
  void cmdBreak(const std::string& arg);
  void cmdTbreak(const std::string& arg);
  void cmdDprintf(const std::string& arg);
  void cmdCondition(const std::string& arg);
  void cmdIgnore(const std::string& arg);
  void cmdDelete(const std::string& arg);
  void cmdWatch(const std::string& arg);
  void cmdDisplay(const std::string& arg);
  void cmdUndisplay(const std::string& arg);
  void cmdRun(const std::string& arg);
  void cmdStart(const std::string& arg);
  void cmdContinue(const std::string& arg);
  void cmdStep(const std::string& arg);
  void cmdNext(const std::string& arg);
  void cmdFinish(const std::string& arg);
  void cmdReverseStep(const std::string& arg);
  void cmdReverseNext(const std::string& arg);
  void cmdReverseContinue(const std::string& arg);
  void cmdUp(const std::string& arg);
  void cmdDown(const std::string& arg);
  void cmdFrame(const std::string& arg);
  void cmdPrint(const std::string& arg);
  void cmdQuad(const std::string& arg);
  void cmdSet(const std::string& arg);
  void cmdInfo(const std::string& arg);
  void cmdBacktrace(const std::string& arg);
  void cmdList(const std::string& arg);
  void cmdQuit(const std::string& arg);
  void cmdHistory(const std::string& arg);
  void cmdThread(const std::string& arg);
  void infoThreads();
  std::string threadLabel(int t) const;  // "2 (vertex 1 (index 1) of the triangle)"

  void infoFrame();
  void infoBreakpoints();
  void infoDraw();
  void selectFrame(int frame);

  Session& s_;
  std::ostream& out_;
  bool json_;
  bool quit_ = false;
  std::string cmd_;   // the name the current command was invoked by
  int listNext_ = 0;  // where a plain `list` continues
  std::string listFile_;
  struct Display {
    int id;
    std::string expr;
  };
  std::vector<Display> displays_;
  std::vector<std::string> historyLines_;  // empty: not a session on a trace's pixel
  Json historyJson_;
  int nextDisplay_ = 1;
  int lastThread_ = -1;  // the thread of the last stop (-1: the debugged one)
};

}  // namespace vgpu::debugger
