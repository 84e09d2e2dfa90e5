#pragma once
// Runs the glint binary ($GLINT_CLI) as a user would, capturing its output.

#include <string>
#include <vector>

namespace glint::test {

struct CliRun {
  int exit_status = -1;  // the process's exit status; 128 + signal if it was killed
  std::string out;       // standard output
  std::string err;       // standard error
};

// Runs `glint ARGS...` with no shell in between, standard input closed, and
// a time limit after which the process is killed (exit_status 128 + 9).
CliRun run_glint(const std::vector<std::string>& args, int timeout_seconds = 120);

// Where a test's scratch file NAME goes (under output_dir()).
std::string scratch_path(const std::string& name);

// An empty folder of the test's own, NAME under output_dir(), emptied first.
std::string fresh_folder(const std::string& name);

// Starts `glint ARGS...` with its output to /dev/null (its standard error to
// the file `error_path` where one is named) and returns its process id, for a
// test that signals it; wait_for_exit gives its wait status (for WIFEXITED,
// WEXITSTATUS), killing it after `timeout_seconds`.
int start_glint(const std::vector<std::string>& args, const std::string& error_path = "");
int wait_for_exit(int pid, int timeout_seconds = 60);

}  // namespace glint::test
