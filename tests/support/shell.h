#pragma once
// Runs a command line through the shell, as a user at a terminal would
// (compilers with pkg-config substitutions, built test drivers).

#include <string>

namespace glint::test {

struct ShellRun {
  int status = -1;     // the exit status; -1 if it could not start or did not exit
  std::string output;  // its standard output (standard error too where the command redirects it)
};

ShellRun run_shell(const std::string& command);

}  // namespace glint::test
