#include "subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace vgpu::tools {
namespace {
constexpr size_t kOutputLimit = 256 * 1024;  // a test that prints more is cut here
}

double monotonicSeconds() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

bool Child::start(const std::vector<std::string>& argv, double timeoutSeconds, std::string* error) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return false;
  }
  if (pid == 0) {
    // Its own process group, so a timeout kills whatever it started too.
    setpgid(0, 0);
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    execv(args[0], args.data());
    const char msg[] = "vgpu conformance: cannot execute the test runner\n";
    ssize_t ignored = write(2, msg, sizeof msg - 1);
    (void)ignored;
    _exit(127);
  }
  setpgid(pid, pid);
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  pid_ = pid;
  fd_ = fds[0];
  started_ = monotonicSeconds();
  deadline_ = started_ + timeoutSeconds;
  return true;
}

bool Child::drain() {
  char buf[8192];
  for (;;) {
    ssize_t n = read(fd_, buf, sizeof buf);
    if (n > 0) {
      if (output_.size() < kOutputLimit) output_.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) return false;
    if (errno == EINTR) continue;
    return errno == EAGAIN || errno == EWOULDBLOCK;
  }
}

bool Child::checkDeadline() {
  if (!killed_ && monotonicSeconds() > deadline_) {
    kill(-pid_, SIGKILL);
    kill(pid_, SIGKILL);
    killed_ = true;
  }
  return killed_;
}

ChildResult Child::finish() {
  ChildResult r;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  if (fd_ >= 0) {
    drain();
    close(fd_);
    fd_ = -1;
  }
  r.seconds = monotonicSeconds() - started_;
  r.timedOut = killed_;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.output = std::move(output_);
  if (r.output.size() >= kOutputLimit) r.output += "\n[output cut at 256 KiB]\n";
  return r;
}

}  // namespace vgpu::tools
