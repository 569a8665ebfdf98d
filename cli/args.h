// Command-line reading shared by the subcommands: options with a value
// ("--name V" or "--name=V", "-jN" for one-letter ones), switches, operands,
// and one wording for every error ("vgpu CMD: ..."; the caller exits with 2).
#pragma once

#include <string>

namespace vgpu::cli {

class Args {
 public:
  Args(const char* command, int argc, char** argv, const char* usage)
      : command_(command), argc_(argc), argv_(argv), usage_(usage) {}

  // Moves to the next argument; false after the last one or after an error.
  bool next();
  const std::string& arg() const { return arg_; }

  // -h / --help: prints the usage on standard output.
  bool help();
  // The switch `name`.
  bool is(const char* name) const { return arg_ == name; }
  // The option `name`, its value in *out (an error when it has none).
  bool value(const char* name, std::string* out);
  // As value(), for a whole number >= min (an error otherwise).
  bool integer(const char* name, int min, int* out);
  // An argument that is not an option.
  bool operand() const { return arg_.empty() || arg_[0] != '-'; }

  // Reports "vgpu CMD: message" (with the usage when asked) and stops next().
  void fail(const std::string& message, bool withUsage = false);
  // "unknown option 'X'" (or argument) with the usage.
  void unknown();
  bool failed() const { return failed_; }
  // Prints the usage on standard error (for a missing operand); returns 2.
  int usageError() const;

 private:
  std::string command_;
  int argc_;
  char** argv_;
  const char* usage_;
  int i_ = 0;
  std::string arg_;
  bool failed_ = false;
};

}  // namespace vgpu::cli
