// Error types shared by every tool.
//
// foldkit::Error carries a chain of context frames, outermost first, so a
// message reads "reading state-GA24.vtu: array 'velocity': 1203 tuples,
// expected 1210". Tools print it once and exit 1. UsageError exits 2.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

namespace foldkit {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message), full_(message) {}
  // Prepends a frame: e.add_context("reading x.vtu") gives "reading x.vtu: <old>".
  Error& add_context(const std::string& frame) {
    full_ = frame + ": " + full_;
    return *this;
  }
  const char* what() const noexcept override { return full_.c_str(); }

 private:
  std::string full_;
};

// Bad command line: exit status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

// Runs f(); any foldkit::Error escaping it gets `frame` prepended. Other
// std::exceptions are wrapped into an Error with the frame.
template <class F>
decltype(auto) with_context(const std::string& frame, F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (Error& e) {
    e.add_context(frame);
    throw;
  } catch (const std::bad_alloc&) {
    throw Error(frame + ": out of memory");
  } catch (const std::exception& e) {
    throw Error(frame + ": " + e.what());
  }
}

}  // namespace foldkit
