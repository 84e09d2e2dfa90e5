#include "support/cli_runner.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "support/image_compare.h"

namespace glint::test {

std::string scratch_path(const std::string& name) { return output_dir() + "/" + name; }

std::string fresh_folder(const std::string& name) {
  const std::string folder = scratch_path(name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

int start_glint(const std::vector<std::string>& args, const std::string& error_path) {
  const char* binary = std::getenv("GLINT_CLI");
  if (binary == nullptr || *binary == '\0') binary = GLINT_DEFAULT_CLI;
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(binary));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    const int devnull = open("/dev/null", O_RDWR);
    dup2(devnull, 0);
    dup2(devnull, 1);
    const int error = error_path.empty() ? devnull : open(error_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(error, 2);
    execv(binary, argv.data());
    _exit(127);
  }
  return child;
}

int wait_for_exit(int pid, int timeout_seconds) {
  int status = 0;
  for (int waited_ms = 0; waitpid(pid, &status, WNOHANG) == 0; waited_ms += 10) {
    if (waited_ms > timeout_seconds * 1000) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    usleep(10000);
  }
  return status;
}

CliRun run_glint(const std::vector<std::string>& args, int timeout_seconds) {
  CliRun run;
  const char* binary = std::getenv("GLINT_CLI");
  if (binary == nullptr || *binary == '\0') binary = GLINT_DEFAULT_CLI;
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) return run;
  const pid_t child = fork();
  if (child == 0) {
    const int devnull = open("/dev/null", O_RDONLY);
    dup2(devnull, 0);
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    close(out_pipe[0]);
    close(err_pipe[0]);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(binary, argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&run.out, &run.err};
  int open_pipes = 2;
  timespec start{};
  clock_gettime(CLOCK_MONOTONIC, &start);
  bool killed = false;
  while (open_pipes > 0) {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec - start.tv_sec > timeout_seconds) {
      kill(child, SIGKILL);
      killed = true;
      break;
    }
    if (poll(fds, 2, 1000) <= 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP)) == 0) continue;
      char buffer[4096];
      const ssize_t got = read(fds[i].fd, buffer, sizeof buffer);
      if (got > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(got));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_pipes;
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0) close(fd.fd);
  int status = 0;
  waitpid(child, &status, 0);
  if (killed)
    run.exit_status = 128 + SIGKILL;
  else if (WIFEXITED(status))
    run.exit_status = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    run.exit_status = 128 + WTERMSIG(status);
  return run;
}

}  // namespace glint::test
