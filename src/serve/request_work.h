#pragma once
// A request whose work runs on its handler's thread and can be stopped
// (a terrain, a planet, a scene's picture): registered with the server's
// live renders (its stop cancels them) and under its session and kind (the
// session's next request of that kind cancels it, as the explorer's next
// view cancels its render), with its client's connection and the server's
// time limit watched while it runs. Without a session only the client's
// leaving, the time limit and the server's stop can cancel it.

#include <memory>
#include <string>

#include "client_connection.h"
#include "render_control.h"

namespace httplib {
struct Request;
}

namespace glint::serve {

class SessionWork {
 public:
  SessionWork(Sessions& sessions, LiveRenders& live, const httplib::Request& request, const std::string& kind,
              double max_seconds);
  SessionWork(const SessionWork&) = delete;
  SessionWork& operator=(const SessionWork&) = delete;
  ~SessionWork();

  const Cancellation& cancellation() const { return *cancellation_; }
  bool cancelled() const { return cancellation_->cancelled(); }
  double max_seconds() const { return max_seconds_; }

 private:
  Sessions& sessions_;
  LiveRenders& live_;
  double max_seconds_;
  std::string key_;
  std::shared_ptr<Cancellation> cancellation_;
  RequestWatch watch_;
};

// The answer to work that was cancelled. 409 Conflict: the session's newer
// request replaced it, so the page, which ignores it, knows it was not an
// error in the parameters (one whose client left is answered alike, to
// nobody, and so is one the server's stop ended). Over the time limit: 503,
// as a Mandelbrot picture.
struct CancelledAnswer {
  int status = 409;
  std::string message;
};
CancelledAnswer cancelled_answer(const std::string& command, const SessionWork& work);

}  // namespace glint::serve
