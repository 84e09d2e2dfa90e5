#pragma once
// `glint serve`: an HTTP server for the browser explorer. It serves the
// single-page app compiled into the binary (src/serve/web) and its
// endpoints (docs/serve.md lists them):
//   GET  /api/{mandelbrot,julia}.png     one picture, the command's PNG for the same options
//   GET  /api/{mandelbrot,julia}.stream  a coarse preview, progress, then the full picture
//   GET  /api/location                   the view as a location file (glint's format)
//   POST /api/location                   a location file (glint's or a .kfr) read into a view
//   GET  /api/files, /api/file?path=P    the location files under the root, and one of them
// Every parameter is checked as the command line checks it; a bad one is
// answered 400 with the command's one-line message. Renders run at most
// `concurrent_renders` at a time, each on `threads` threads; one superseded
// by a newer request of the same session, one whose client has gone (for
// streams) and one over the time limit are cancelled at once.
//
// The library never prints: the caller reports the address and any warning.

#include <cstddef>
#include <memory>
#include <string>

#include <glint/core/result.h>
#include <glint/serve/escape_query.h>

namespace glint::serve {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;              // 0: any free port (Server::port() says which)
  std::string root = ".";       // no endpoint reads outside this folder
  unsigned threads = 0;         // per render (0: all cores)
  unsigned concurrent_renders = 2;
  std::size_t max_waiting_renders = 64;       // beyond this a render is refused (503), not queued
  std::size_t max_upload_bytes = 1u << 20;    // a request's body (a location file)
  unsigned connection_threads = 64;           // connections answered at once
  RequestLimits limits;
};

// Whether `host` is a loopback address (127.0.0.0/8, ::1, localhost): any
// other is reachable from outside, which the caller should warn about.
bool is_loopback_host(const std::string& host);

class Server {
 public:
  // Checks the options (the root is an existing folder), binds and starts
  // answering on a thread of its own. A port in use is an error naming it.
  static Result<std::unique_ptr<Server>> start(const ServerOptions& options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  int port() const;
  std::string url() const;  // http://HOST:PORT/
  // Stops answering, cancels every render and waits for them.
  void stop();
  // Blocks until stop() (from another thread) has stopped the server.
  void wait();

  // Renders in progress or waiting for a slot (pictures, streams, terrains
  // and planets), for tests of cancellation.
  std::size_t active_renders() const;
  // Of all the server's pictures (scene frames too), those holding one of
  // the `concurrent_renders` slots, and those waiting for one: for tests
  // that must know which request holds the slot before sending the next.
  std::size_t running_renders() const;
  std::size_t waiting_renders() const;
  // Renders cancelled so far (superseded, abandoned or over time).
  std::size_t cancelled_renders() const;

  struct State;

 private:
  explicit Server(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace glint::serve
