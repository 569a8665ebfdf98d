// The interactive debugger's line editor: libedit (its readline interface), so the keys people
// know work: emacs editing, up/down and Ctrl-R through the history, Tab completion. Used only
// when standard input is a terminal; scripts and pipes read plain lines.
#pragma once

#include <string>
#include <vector>

namespace vgpu::debugger {

class LineEditor {
 public:
  LineEditor();
  ~LineEditor();
  // False at end of input (Ctrl-D on an empty line).
  bool read(const std::string& prompt, std::string* line);
  // What Tab completes: the first word from `commands`, later words from `words` (names in scope).
  void setCompletions(std::vector<std::string> commands, std::vector<std::string> words);
};

}  // namespace vgpu::debugger
