#include "client_connection.h"

#include <filesystem>
#include <string>

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <httplib.h>

namespace glint::serve {

namespace {

// A socket address as httplib writes a request's (numeric host, port).
bool address_of(const sockaddr_storage& address, socklen_t length, std::string& host, int& port) {
  char name[NI_MAXHOST];
  if (getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, name, sizeof name, nullptr, 0,
                  NI_NUMERICHOST) != 0)
    return false;
  host = name;
  if (address.ss_family == AF_INET) {
    port = ntohs(reinterpret_cast<const sockaddr_in&>(address).sin_port);
  } else if (address.ss_family == AF_INET6) {
    port = ntohs(reinterpret_cast<const sockaddr_in6&>(address).sin6_port);
  } else {
    return false;
  }
  return true;
}

bool is_connection_of(int descriptor, const httplib::Request& request) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  std::string host;
  int port = -1;
  if (getsockname(descriptor, reinterpret_cast<sockaddr*>(&address), &length) != 0 ||
      !address_of(address, length, host, port) || port != request.local_port || host != request.local_addr)
    return false;
  length = sizeof address;
  return getpeername(descriptor, reinterpret_cast<sockaddr*>(&address), &length) == 0 &&
         address_of(address, length, host, port) && port == request.remote_port && host == request.remote_addr;
}

}  // namespace

ClientConnection::ClientConnection(const httplib::Request& request) {
  if (request.remote_port < 0 || request.local_port < 0) return;
  std::error_code ec;
  for (std::filesystem::directory_iterator it("/proc/self/fd", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const int descriptor = std::stoi(name);
    if (is_connection_of(descriptor, request)) {
      socket_ = descriptor;
      return;
    }
  }
}

bool ClientConnection::still_open() const {
  if (socket_ < 0) return true;
  pollfd entry{socket_, POLLRDHUP, 0};
  if (poll(&entry, 1, 0) <= 0) return true;
  return (entry.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) == 0;
}

RequestWatch::RequestWatch(const ClientConnection& connection, std::function<void()> gone,
                           std::chrono::steady_clock::time_point deadline, std::function<void()> late,
                           std::chrono::milliseconds period)
    : thread_([this, connection, gone = std::move(gone), deadline, late = std::move(late), period] {
        std::unique_lock guard(lock_);
        while (!stop_.wait_for(guard, period, [this] { return stopping_; })) {
          if (!connection.still_open()) return gone();
          if (std::chrono::steady_clock::now() >= deadline) return late();
        }
      }) {}

RequestWatch::~RequestWatch() {
  {
    const std::lock_guard guard(lock_);
    stopping_ = true;
  }
  stop_.notify_one();
  thread_.join();
}

}  // namespace glint::serve
