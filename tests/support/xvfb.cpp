#include "support/xvfb.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>

namespace glint::test {

Result<XServer> start_xvfb(int width, int height) {
  int fds[2];
  if (pipe(fds) != 0) return make_error("pipe failed");
  const pid_t parent = getpid();
  XServer server;
  server.pid = fork();
  if (server.pid < 0) return make_error("fork failed");
  if (server.pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    close(fds[0]);
    const int null = open("/dev/null", O_RDWR);
    dup2(null, STDIN_FILENO);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    char fd[16], screen[48];
    std::snprintf(fd, sizeof fd, "%d", fds[1]);
    std::snprintf(screen, sizeof screen, "%dx%dx24", width, height);
    execlp("Xvfb", "Xvfb", "-displayfd", fd, "-screen", "0", screen, "-nolisten", "tcp", "-noreset",
           static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;
    char buffer[32];
    const ssize_t got = read(fds[0], buffer, sizeof buffer);
    if (got <= 0) break;
    text.append(buffer, std::size_t(got));
  }
  close(fds[0]);
  if (text.find('\n') == std::string::npos) {
    stop_xvfb(server);
    return make_error("Xvfb did not start (is the xvfb package installed?)");
  }
  server.display = ":" + text.substr(0, text.find('\n'));
  return server;
}

void stop_xvfb(XServer& server) {
  if (server.pid <= 0) return;
  kill(server.pid, SIGTERM);
  waitpid(server.pid, nullptr, 0);
  server = XServer{};
}

}  // namespace glint::test
