#pragma once
// How the server keeps renders bounded: a gate that lets a fixed number run
// at once (the others wait, a bounded number of them), a cancellation that
// remembers why it happened, and sessions, in which a newer render cancels
// the one before it.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <glint/core/result.h>

namespace glint::serve {

enum class CancelReason { none, superseded, disconnected, over_time, stopping };

class Cancellation {
 public:
  // The first reason given is kept.
  void cancel(CancelReason reason) {
    int none = static_cast<int>(CancelReason::none);
    reason_.compare_exchange_strong(none, static_cast<int>(reason));
    flag_.store(true);
  }
  bool cancelled() const { return flag_.load(); }
  CancelReason reason() const { return static_cast<CancelReason>(reason_.load()); }
  const std::atomic<bool>* flag() const { return &flag_; }

 private:
  std::atomic<bool> flag_{false};
  std::atomic<int> reason_{static_cast<int>(CancelReason::none)};
};

// At most `slots` renders at once; at most `max_waiting` more wait, in order.
class RenderGate {
 public:
  RenderGate(unsigned slots, std::size_t max_waiting) : slots_(slots), free_(slots), max_waiting_(max_waiting) {}

  // Holds a slot until destroyed.
  class Slot {
   public:
    explicit Slot(RenderGate* gate) : gate_(gate) {}
    Slot(Slot&& other) noexcept : gate_(other.gate_) { other.gate_ = nullptr; }
    Slot& operator=(Slot&&) = delete;
    ~Slot() {
      if (gate_ != nullptr) gate_->release();
    }

   private:
    RenderGate* gate_;
  };

  // Waits for a slot. Fails when too many renders wait already, or when
  // `cancellation` is cancelled while this one waits.
  Result<Slot> acquire(const Cancellation& cancellation);
  // Wakes every waiting render so that cancelled ones leave.
  void wake_all();

  // Slots held now, and renders waiting for one: for tests that must know
  // which request holds the slot before they send the next.
  std::size_t held() const;
  std::size_t waiting() const;

 private:
  void release();

  mutable std::mutex lock_;
  std::condition_variable changed_;
  unsigned slots_;
  unsigned free_;
  std::size_t waiting_ = 0;
  std::size_t max_waiting_;
};

// Every render in progress or waiting for a slot (the explorer's, the scene
// viewer's, the workbench's), so that stopping the server cancels them all.
class LiveRenders {
 public:
  // Registers `cancellation`, cancelled at once if the server is stopping.
  void add(const std::shared_ptr<Cancellation>& cancellation);
  void remove(const std::shared_ptr<Cancellation>& cancellation);
  // Cancels every render registered, and each one registered from now on.
  void stop_all();
  std::size_t size() const;

 private:
  mutable std::mutex lock_;
  std::set<std::shared_ptr<Cancellation>> live_;
  bool stopping_ = false;
};

// Each session's render in progress; starting another cancels it.
class Sessions {
 public:
  // Registers `cancellation` as `session`'s render, cancelling the one it
  // replaces. An empty session id belongs to no session.
  void begin(const std::string& session, const std::shared_ptr<Cancellation>& cancellation);
  // Forgets the render if it is still the session's.
  void end(const std::string& session, const std::shared_ptr<Cancellation>& cancellation);

 private:
  std::mutex lock_;
  std::map<std::string, std::weak_ptr<Cancellation>> current_;
};

}  // namespace glint::serve
