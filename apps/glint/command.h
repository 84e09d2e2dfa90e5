#pragma once
// The CLI's subcommands register themselves here, one file each (cmd_*.cpp),
// so that main.cpp knows none of them by name.

#include <functional>
#include <string>

#include <sys/types.h>

#include <CLI/CLI.hpp>

#include <glint/core/result.h>

namespace glint::cli {

// Exit statuses: 0 success, 1 a failure while running, 2 bad usage or input.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

struct Command {
  std::string name;
  std::string summary;
  // Adds the command's options to `app` and returns what runs it; the
  // returned function's value is the exit status.
  std::function<std::function<int()>(CLI::App& app)> setup;
};

// Registers a subcommand; call it from a namespace-scope initialiser.
bool register_command(Command command);

// main() takes SIGINT, SIGTERM and SIGHUP in a thread of its own, blocked in
// every other one; a forked child calls this before exec so that the program
// it runs gets them as usual.
void unblock_signals_for_child();

// `glint run`'s child. While one runs, a stopping signal is passed on to it
// instead of ending glint: the run waits for the child to end, removes what
// the child left unfinished and ends with 128 + the signal. start_child calls
// `fork_child` (which returns fork()'s value) so that no signal falls between
// the fork and the registration; child_ending is called once the child has
// ended but before it is reaped (so a late signal never reaches a reused
// process id), after which signals are only recorded. forwarded_signal is
// the first signal passed on or recorded, or 0.
pid_t start_child(const std::function<pid_t()>& fork_child);
void child_ending();
int forwarded_signal();

// Prints "glint: MESSAGE" on standard error and returns `status`; after
// silence_reports() (the ranks of an MPI run but the first) it only returns.
void silence_reports();
int report(const std::string& message, int status);
inline int report(const Error& error, int status) { return report(error.message(), status); }

}  // namespace glint::cli
