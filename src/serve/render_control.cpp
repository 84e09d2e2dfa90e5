#include "render_control.h"

#include <chrono>

namespace glint::serve {

Result<RenderGate::Slot> RenderGate::acquire(const Cancellation& cancellation) {
  std::unique_lock guard(lock_);
  if (free_ == 0 && waiting_ >= max_waiting_)
    return make_error("the server is busy: " + std::to_string(waiting_) + " pictures wait already; try again");
  ++waiting_;
  // A short timeout as well as the notification: a cancellation does not
  // notify this gate, it only sets the flag.
  while (free_ == 0 && !cancellation.cancelled()) changed_.wait_for(guard, std::chrono::milliseconds(20));
  --waiting_;
  if (cancellation.cancelled()) return make_error("cancelled while waiting");
  --free_;
  return Slot(this);
}

void RenderGate::wake_all() { changed_.notify_all(); }

std::size_t RenderGate::held() const {
  const std::lock_guard guard(lock_);
  return slots_ - free_;
}

std::size_t RenderGate::waiting() const {
  const std::lock_guard guard(lock_);
  return waiting_;
}

void LiveRenders::add(const std::shared_ptr<Cancellation>& cancellation) {
  const std::lock_guard guard(lock_);
  live_.insert(cancellation);
  if (stopping_) cancellation->cancel(CancelReason::stopping);
}

void LiveRenders::remove(const std::shared_ptr<Cancellation>& cancellation) {
  const std::lock_guard guard(lock_);
  live_.erase(cancellation);
}

void LiveRenders::stop_all() {
  const std::lock_guard guard(lock_);
  stopping_ = true;
  for (const auto& cancellation : live_) cancellation->cancel(CancelReason::stopping);
}

std::size_t LiveRenders::size() const {
  const std::lock_guard guard(lock_);
  return live_.size();
}

void RenderGate::release() {
  {
    const std::lock_guard guard(lock_);
    ++free_;
  }
  changed_.notify_one();
}

void Sessions::begin(const std::string& session, const std::shared_ptr<Cancellation>& cancellation) {
  if (session.empty()) return;
  std::shared_ptr<Cancellation> previous;
  {
    const std::lock_guard guard(lock_);
    std::weak_ptr<Cancellation>& slot = current_[session];
    previous = slot.lock();
    slot = cancellation;
  }
  if (previous && previous != cancellation) previous->cancel(CancelReason::superseded);
}

void Sessions::end(const std::string& session, const std::shared_ptr<Cancellation>& cancellation) {
  if (session.empty()) return;
  const std::lock_guard guard(lock_);
  const auto found = current_.find(session);
  if (found != current_.end() && (found->second.expired() || found->second.lock() == cancellation))
    current_.erase(found);
}

}  // namespace glint::serve
