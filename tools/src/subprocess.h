// Child processes with a deadline, for running each conformance test in isolation.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace vgpu::tools {

struct ChildResult {
  bool timedOut = false;
  int exitCode = -1;  // when it exited normally
  int signal = 0;     // when a signal ended it
  std::string output; // stdout and stderr together (truncated to a limit)
  double seconds = 0;
};

// A running child whose stdout and stderr go to one pipe.
class Child {
 public:
  // Starts argv[0] with argv; false with *error when it cannot.
  bool start(const std::vector<std::string>& argv, double timeoutSeconds, std::string* error);
  int fd() const { return fd_; }
  // Reads what is available; returns false once the pipe is closed.
  bool drain();
  // True when the deadline has passed (then the process group is killed).
  bool checkDeadline();
  // Waits for the exit (after the pipe closed or the kill) and returns the result.
  ChildResult finish();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  double started_ = 0, deadline_ = 0;
  bool killed_ = false;
  std::string output_;
};

double monotonicSeconds();

}  // namespace vgpu::tools
