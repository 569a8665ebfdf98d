#include "line_editor.h"

#include <termios.h>
#include <unistd.h>

#include <cstdio>

namespace vgpu::debugger {

namespace {

void put(const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    ssize_t n = ::write(STDOUT_FILENO, s.data() + done, s.size() - done);
    if (n <= 0) return;
    done += size_t(n);
  }
}

int getByte() {
  unsigned char c;
  ssize_t n = ::read(STDIN_FILENO, &c, 1);
  return n == 1 ? c : -1;
}

// Restores the terminal on every way out of read(); TCSADRAIN keeps what was typed ahead.
struct RawMode {
  termios saved{};
  bool ok = false;
  RawMode() {
    if (tcgetattr(STDIN_FILENO, &saved) != 0) return;
    termios raw = saved;
    raw.c_lflag &= ~tcflag_t(ICANON | ECHO | ISIG | IEXTEN);
    raw.c_iflag &= ~tcflag_t(IXON | ICRNL);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    ok = tcsetattr(STDIN_FILENO, TCSADRAIN, &raw) == 0;
  }
  ~RawMode() {
    if (ok) tcsetattr(STDIN_FILENO, TCSADRAIN, &saved);
  }
};

}  // namespace

bool LineEditor::read(const std::string& prompt, std::string* out) {
  RawMode raw;
  if (!raw.ok) {
    // Not a terminal after all: a plain line.
    put(prompt);
    std::string line;
    int c;
    while ((c = getByte()) >= 0 && c != '\n') line += char(c);
    if (c < 0 && line.empty()) return false;
    *out = line;
    return true;
  }
  std::string line;
  size_t cursor = 0;
  size_t hist = history_.size();
  std::string pending;  // the line being typed while browsing the history
  auto redraw = [&]() {
    put("\r" + prompt + line + "\x1b[K");
    if (cursor < line.size()) put("\x1b[" + std::to_string(line.size() - cursor) + "D");
  };
  put(prompt);
  for (;;) {
    int c = getByte();
    if (c < 0) return false;
    if (c == '\r' || c == '\n') {
      put("\r\n");
      break;
    }
    if (c == 4) {  // Ctrl-D
      if (line.empty()) {
        put("\r\n");
        return false;
      }
      if (cursor < line.size()) line.erase(cursor, 1);
    } else if (c == 3) {  // Ctrl-C
      line.clear();
      cursor = 0;
      put("^C\r\n" + prompt);
      continue;
    } else if (c == 127 || c == 8) {
      if (cursor > 0) line.erase(--cursor, 1);
    } else if (c == 1) {
      cursor = 0;
    } else if (c == 5) {
      cursor = line.size();
    } else if (c == 21) {  // Ctrl-U
      line.erase(0, cursor);
      cursor = 0;
    } else if (c == 27) {
      int a = getByte();
      if (a != '[' && a != 'O') continue;
      int b = getByte();
      if (b == 'A' || b == 'B') {
        if (hist == history_.size()) pending = line;
        if (b == 'A' && hist > 0) --hist;
        if (b == 'B' && hist < history_.size()) ++hist;
        line = hist == history_.size() ? pending : history_[hist];
        cursor = line.size();
      } else if (b == 'C') {
        if (cursor < line.size()) ++cursor;
      } else if (b == 'D') {
        if (cursor > 0) --cursor;
      } else if (b == 'H') {
        cursor = 0;
      } else if (b == 'F') {
        cursor = line.size();
      } else if (b >= '0' && b <= '9') {
        int t = getByte();  // ESC [ 3 ~ is Delete, 1~/7~ Home, 4~/8~ End
        if (t == '~' && b == '3' && cursor < line.size()) line.erase(cursor, 1);
        if (t == '~' && (b == '1' || b == '7')) cursor = 0;
        if (t == '~' && (b == '4' || b == '8')) cursor = line.size();
      }
    } else if (c >= 32) {
      line.insert(cursor++, 1, char(c));
    }
    redraw();
  }
  if (!line.empty() && (history_.empty() || history_.back() != line)) history_.push_back(line);
  *out = line;
  return true;
}

}  // namespace vgpu::debugger
