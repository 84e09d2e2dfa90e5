#pragma once
// Error values for bad input. The library never prints or exits: every
// function that can fail on user input returns a Result carrying where the
// problem is (file:line:column, or a scene key's path) and what was expected.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace glint {

struct Error {
  std::string where;  // "scene.json:14:7", "scene.json", "model.obj:12:3" or empty
  std::string what;   // what is wrong, and what was expected

  [[nodiscard]] std::string message() const { return where.empty() ? what : where + ": " + what; }
};

// Adds context in front of an error's location: a file name before a key path.
inline Error with_location(Error error, const std::string& outer) {
  error.where = error.where.empty() ? outer : outer + ": " + error.where;
  return error;
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT

  [[nodiscard]] bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  [[nodiscard]] const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success, or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT

  [[nodiscard]] bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const Error& error() const {
    assert(failed_);
    return error_;
  }

 private:
  Error error_;
  bool failed_ = false;
};

inline Error make_error(std::string what, std::string where = {}) { return Error{std::move(where), std::move(what)}; }

}  // namespace glint

// Propagates an error from an expression returning Result or Status.
#define GLINT_TRY(expr)                                       \
  do {                                                        \
    auto glint_try_result_ = (expr);                          \
    if (!glint_try_result_) return glint_try_result_.error(); \
  } while (false)
