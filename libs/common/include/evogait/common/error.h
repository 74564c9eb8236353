// One error vocabulary for the whole project.
//
// Core libraries throw evogait::Error for invalid user input (a bad genome, a malformed config)
// and for failed external resources (a missing file, a database error). Broken internal
// invariants are bugs and abort instead. Service shells catch Error at their boundary and map
// the code onto an exit status, an HTTP status or an error field in a DDS reply; no exception
// crosses a service boundary.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace evogait {

enum class ErrorCode {
  kInvalidArgument,     // the caller gave bad input; the message names the field
  kNotFound,            // a file, experiment or other named thing does not exist
  kFailedPrecondition,  // the request is valid but the system is not in a state to run it
  kResourceExhausted,   // a limit that protects the machine was exceeded
  kInternal,            // an external component (SQLite, Bullet, the OS) failed
};

std::string_view ToString(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

[[noreturn]] inline void ThrowInvalid(const std::string& message) {
  throw Error(ErrorCode::kInvalidArgument, message);
}

}  // namespace evogait
