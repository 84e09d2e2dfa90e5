// glint serve: the browser explorer, an HTTP server on this machine.

#include <cstdio>
#include <memory>
#include <string>

#include <glint/serve/server.h>

#include "command.h"
#include "option_checks.h"

namespace glint::cli {
namespace {

struct ServeOptions {
  serve::ServerOptions server;
  long long max_pixels = -1, max_iterations = -1;
  double time_limit = -1;
};

int run_serve(ServeOptions& o) {
  if (o.max_pixels != -1) o.server.limits.max_pixels = static_cast<std::size_t>(o.max_pixels);
  if (o.max_iterations != -1) o.server.limits.max_iterations = static_cast<std::uint32_t>(o.max_iterations);
  if (o.time_limit != -1) o.server.limits.max_seconds = o.time_limit;
  auto server = serve::Server::start(o.server);
  if (!server) return report(with_location(server.error(), "serve"), exit_bad_input);
  if (!serve::is_loopback_host(o.server.host))
    report("serve: warning: listening on " + o.server.host +
               ", not only this machine: anyone who can reach it can render here and read the location files "
               "under " + o.server.root,
           exit_ok);
  std::printf("glint serve: %s (Ctrl-C stops)\n", (*server)->url().c_str());
  std::fflush(stdout);
  (*server)->wait();
  return report("serve: the server stopped listening", exit_failure);
}

std::function<int()> setup_serve(CLI::App& app) {
  auto o = std::make_shared<ServeOptions>();
  app.add_option("--port", o->server.port, "TCP port (default 8080; 0: any free one, printed)")
      ->check(whole_number(0, 65535));
  app.add_option("--host", o->server.host,
                 "Address to listen on (default 127.0.0.1, this machine only; any other is reachable from "
                 "outside, with a warning)")
      ->check(non_empty());
  app.add_option("--root", o->server.root,
                 "Folder whose location files the pages may open (default: the current folder); nothing outside "
                 "it is read")
      ->check(non_empty());
  app.add_option("--threads", o->server.threads, "Threads per picture (default: all cores)")
      ->check(whole_number(0, 1024));
  app.add_option("--max-pixels", o->max_pixels, "Largest picture, in pixels (default 4194304, 2048x2048)")
      ->check(whole_number(1, escape::max_image_pixels));
  app.add_option("--max-iterations", o->max_iterations, "Most iterations a picture may ask for (default 10000000)")
      ->check(whole_number(1, escape::max_iteration_limit));
  app.add_option("--time-limit", o->time_limit, "Seconds one picture may take (default 60)")
      ->check(finite_number(0.1, 86400));
  app.footer(
      "Memory: at most two pictures render at once, each about 35 bytes per pixel (150 MB at the default "
      "limit) plus a deep view's reference orbit; more requests wait (64 at most) or are refused");
  return [o] { return run_serve(*o); };
}

const bool registered = register_command({
    "serve",
    "Serve the browser explorer (deep-zoom Mandelbrot and Julia sets) on http://127.0.0.1:8080/",
    setup_serve,
});

}  // namespace
}  // namespace glint::cli
