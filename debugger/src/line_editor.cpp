// libedit's readline interface: one editor per process (readline's state is global).
#include "line_editor.h"

#include <editline/readline.h>

#include <cstdlib>
#include <cstring>

namespace vgpu::debugger {

namespace {

std::vector<std::string> gCommands, gWords;
const std::vector<std::string>* gCandidates = nullptr;

char* generate(const char* text, int state) {
  static size_t next;
  if (state == 0) next = 0;
  size_t n = std::strlen(text);
  while (gCandidates && next < gCandidates->size()) {
    const std::string& c = (*gCandidates)[next++];
    if (c.compare(0, n, text) == 0) return strdup(c.c_str());
  }
  return nullptr;
}

char** complete(const char* text, int start, int) {
  // The first word is a command; after it, names in scope (and info's subjects).
  gCandidates = start == 0 ? &gCommands : &gWords;
  rl_attempted_completion_over = 1;  // no file names
  return rl_completion_matches(text, generate);
}

}  // namespace

LineEditor::LineEditor() {
  rl_readline_name = "vgpu";
  rl_attempted_completion_function = complete;
  using_history();
}

LineEditor::~LineEditor() = default;

void LineEditor::setCompletions(std::vector<std::string> commands, std::vector<std::string> words) {
  gCommands = std::move(commands);
  gWords = std::move(words);
}

bool LineEditor::read(const std::string& prompt, std::string* line) {
  char* got = readline(prompt.c_str());
  if (!got) return false;
  *line = got;
  std::free(got);
  if (line->find_first_not_of(" \t") != std::string::npos) {
    // Like gdb, a repeated line is kept once.
    HIST_ENTRY* last = history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
    if (!last || *line != last->line) add_history(line->c_str());
  }
  return true;
}

}  // namespace vgpu::debugger
