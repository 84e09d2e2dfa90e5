#include "request_work.h"

#include <chrono>
#include <cstdio>

#include <httplib.h>

#include <glint/serve/escape_query.h>

namespace glint::serve {

SessionWork::SessionWork(Sessions& sessions, LiveRenders& live, const httplib::Request& request,
                         const std::string& kind, double max_seconds)
    : sessions_(sessions),
      live_(live),
      max_seconds_(max_seconds),
      cancellation_(std::make_shared<Cancellation>()),
      watch_(
          ClientConnection(request), [c = cancellation_] { c->cancel(CancelReason::disconnected); },
          std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(max_seconds * 1000)),
          [c = cancellation_] { c->cancel(CancelReason::over_time); }) {
  const std::string session = request.get_param_value(session_parameter);
  if (!session.empty()) key_ = session + " " + kind;
  live_.add(cancellation_);
  sessions_.begin(key_, cancellation_);
}

SessionWork::~SessionWork() {
  sessions_.end(key_, cancellation_);
  live_.remove(cancellation_);
}

CancelledAnswer cancelled_answer(const std::string& command, const SessionWork& work) {
  switch (work.cancellation().reason()) {
    case CancelReason::over_time: {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", work.max_seconds());
      return {503, command + ": stopped after " + seconds +
                       " s, this server's time limit for one picture; ask for a smaller size or fewer samples"};
    }
    case CancelReason::disconnected: return {409, command + ": cancelled: the client went away"};
    case CancelReason::stopping: return {409, command + ": cancelled: the server is stopping"};
    default: return {409, command + ": cancelled: a newer request of this session replaced it"};
  }
}

}  // namespace glint::serve
