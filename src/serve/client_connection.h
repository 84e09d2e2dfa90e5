#pragma once
// Whether a request's client is still there. cpp-httplib 0.11.4 gives a
// handler neither its socket nor a way to ask (a chunked response's
// DataSink::is_writable polls for room to write, which a closed peer still
// has, and the first write after the peer's close succeeds too). The
// request names both ends of its connection (local and remote address and
// port), so the connection's socket is found among the process's open
// descriptors by those, and polled: a client that closed its connection
// (a closed tab, a superseded fetch aborted, a killed curl) has sent its FIN
// (POLLRDHUP) or reset it (POLLHUP, POLLERR). A client that only shut down
// its sending side reads as gone too; browsers do not.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace httplib {
struct Request;
}

namespace glint::serve {

class ClientConnection {
 public:
  // Finds the request's socket (about two system calls per open descriptor
  // of the process); where none matches, the client always reads as there.
  explicit ClientConnection(const httplib::Request& request);

  [[nodiscard]] bool found() const { return socket_ >= 0; }
  // False once the client has closed or reset the connection. The socket
  // stays the request's while its handler (or content provider) runs, so
  // this is asked only from them.
  [[nodiscard]] bool still_open() const;

 private:
  int socket_ = -1;
};

// Watches a request whose handler does its work on its own thread (the
// workbench's terrains and planets), on a thread of its own, looking every
// `period` until destroyed: calls `gone` once when the client of
// `connection` closes it, or `late` once `deadline` has passed, and stops
// looking.
class RequestWatch {
 public:
  RequestWatch(const ClientConnection& connection, std::function<void()> gone,
               std::chrono::steady_clock::time_point deadline, std::function<void()> late,
               std::chrono::milliseconds period = std::chrono::milliseconds(50));
  RequestWatch(const RequestWatch&) = delete;
  RequestWatch& operator=(const RequestWatch&) = delete;
  ~RequestWatch();

 private:
  std::mutex lock_;
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread thread_;  // last: it starts once the others exist
};

}  // namespace glint::serve
