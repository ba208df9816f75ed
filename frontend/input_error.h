#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <variant>

#include <cassert>

namespace contextslam::frontend {

// What is wrong with an input: the file, the 1-based line (0 when the whole file is at fault)
// and a reason a user can act on.
struct InputError {
  std::string file;
  std::size_t line = 0;
  std::string reason;

  // "file:line: reason", the form compilers use, so editors can jump to it.
  std::string ToString() const {
    if (line == 0) return file + ": " + reason;
    return file + ":" + std::to_string(line) + ": " + reason;
  }
};

// Either a value or the InputError that prevented it. Library code returns this for bad input;
// only apps/ turns an error into an exit code.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}           // NOLINT: implicit by design
  Result(InputError error) : state_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<T>(state_);
  }
  T& value() & {
    assert(ok());
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(state_));
  }
  const InputError& error() const {
    assert(!ok());
    return std::get<InputError>(state_);
  }

 private:
  std::variant<T, InputError> state_;
};

}  // namespace contextslam::frontend
