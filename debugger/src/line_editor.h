// A minimal line editor for the interactive debugger (raw termios): left/right, home/end,
// backspace/delete, up/down through the history, Ctrl-C clears, Ctrl-D on an empty line ends.
// Used only when standard input is a terminal; scripts and pipes read plain lines.
#pragma once

#include <string>
#include <vector>

namespace vgpu::debugger {

class LineEditor {
 public:
  // False at end of input.
  bool read(const std::string& prompt, std::string* line);
  const std::vector<std::string>& history() const { return history_; }

 private:
  std::vector<std::string> history_;
};

}  // namespace vgpu::debugger
