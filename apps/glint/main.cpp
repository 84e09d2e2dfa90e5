// glint: the command-line tool over the public API.

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <pthread.h>
#include <unistd.h>

#include <glint/cluster/session.h>
#include <glint/core/file.h>
#include <glint/core/text.h>

#include "command.h"

namespace glint::cli {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

sigset_t stopping_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals, signal);
  return signals;
}

// glint run's child: none (0), running (its id), or ended and not yet reaped (-1).
struct Child {
  std::mutex lock;
  pid_t pid = 0;
  int signal = 0;
};

Child& child() {
  static Child state;
  return state;
}

// Set by silence_reports(): the ranks of an MPI run but the first print nothing.
std::atomic<bool> reports_silenced{false};

// SIGINT, SIGTERM and SIGHUP go to one thread, which removes the temporary
// output files and ends the program with 128 + the signal, or, while glint
// run's child runs, passes the signal on to it. Blocked here, before any
// other thread starts, so that every thread inherits the mask and no write is
// cut short by a handler; a thread (not a handler) may take the lock that
// keeps temporary files from escaping.
void stop_cleanly_on_signals() {
  const sigset_t signals = stopping_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread([signals] {
    for (;;) {
      int signal = 0;
      if (sigwait(&signals, &signal) != 0) return;
      {
        Child& running = child();
        const std::lock_guard guard(running.lock);
        if (running.pid != 0) {
          if (running.signal == 0) running.signal = signal;
          if (running.pid > 0) ::kill(running.pid, signal);
          continue;
        }
      }
      glint::remove_temporary_files();
      // A progress bar may hold the line: start a new one. Under mpirun,
      // which stops the other ranks when one fails, the root alone says so.
      if (!reports_silenced)
        std::fprintf(stderr, "%sglint: stopped by SIG%s; unfinished outputs removed\n",
                     isatty(STDERR_FILENO) != 0 ? "\n" : "", sigabbrev_np(signal));
      _exit(128 + signal);
    }
  }).detach();
}

}  // namespace

void unblock_signals_for_child() {
  const sigset_t signals = stopping_signals();
  sigprocmask(SIG_UNBLOCK, &signals, nullptr);
}

pid_t start_child(const std::function<pid_t()>& fork_child) {
  Child& running = child();
  const std::lock_guard guard(running.lock);
  const pid_t pid = fork_child();
  if (pid > 0) running.pid = pid;
  return pid;
}

void child_ending() {
  Child& running = child();
  const std::lock_guard guard(running.lock);
  running.pid = -1;
}

int forwarded_signal() {
  Child& running = child();
  const std::lock_guard guard(running.lock);
  return running.signal;
}

bool register_command(Command command) {
  registry().push_back(std::move(command));
  return true;
}

void silence_reports() { reports_silenced = true; }

int report(const std::string& message, int status) {
  if (reports_silenced) return status;
  // Messages quote input (file names, tokens, option values): escaped and cut
  // here, whatever their source, each stays one line of bounded length.
  std::fprintf(stderr, "glint: %s\n", quoted_excerpt(message, 1000).c_str());
  return status;
}

}  // namespace glint::cli

int main(int argc, char** argv) {
  using namespace glint::cli;
  // Under mpirun the root alone reports, from the start: a rank that mpirun
  // stops (after another failed) may not have reached its MPI session yet.
  if (glint::cluster::launcher_rank() > 0) silence_reports();
  stop_cleanly_on_signals();
  CLI::App app{"glint: the classic graphics course's OpenGL 1.x pipeline, geometry, colour and fractals, headless"};
  app.set_version_flag("--version", std::string("glint ") + GLINT_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  std::map<CLI::App*, std::function<int()>> runners;
  auto sorted = registry();
  std::sort(sorted.begin(), sorted.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  for (const Command& command : sorted) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    runners[sub] = command.setup(*sub);
  }

  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Show help for a command: glint help COMMAND");
  help->add_option("command", help_topic, "The command to describe");

  // CLI11 would answer a misspelt command with "A subcommand is required".
  const std::vector<CLI::App*> subcommands = app.get_subcommands({});
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(subcommands.begin(), subcommands.end(), [&](CLI::App* sub) { return sub->check_name(argv[1]); }))
    return report("unknown command '" + std::string(argv[1]) + "'; run 'glint --help' for the list", exit_bad_input);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return exit_ok;
  } catch (const CLI::CallForAllHelp&) {
    std::printf("%s", app.help("", CLI::AppFormatMode::All).c_str());
    return exit_ok;
  } catch (const CLI::CallForVersion& e) {
    std::printf("%s\n", e.what());
    return exit_ok;
  } catch (const CLI::ParseError& e) {
    return report(e.what(), exit_bad_input);
  }

  if (help->parsed()) {
    if (help_topic.empty()) {
      std::printf("%s", app.help().c_str());
      return exit_ok;
    }
    for (CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == help_topic) {
        std::printf("%s", sub->help().c_str());
        return exit_ok;
      }
    }
    return report("no command named '" + help_topic + "'; run 'glint --help' for the list", exit_bad_input);
  }
  for (auto& [sub, run] : runners) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const std::bad_alloc&) {
        return report("out of memory", exit_failure);
      }
    }
  }
  return report("no command given; run 'glint --help'", exit_bad_input);
}
