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
  kUnavailable,         // a component the request needs is not there (no live worker)
  kDeadlineExceeded,    // no answer within the time allowed
  kUnsupportedVersion,  // a peer speaks another protocol version
  kInternal,            // an external component (SQLite, Bullet, the OS) failed
  kUnauthenticated,     // the request lacks the credentials it needs (the bearer token)
  kMethodNotAllowed,    // the resource exists, but not with that method
  kUnsupportedMediaType,  // a body in a format the receiver does not read
};

// Every code, in declaration order (for tables and tests).
inline constexpr ErrorCode kErrorCodes[] = {
    ErrorCode::kInvalidArgument,    ErrorCode::kNotFound,    ErrorCode::kFailedPrecondition,
    ErrorCode::kResourceExhausted,  ErrorCode::kUnavailable, ErrorCode::kDeadlineExceeded,
    ErrorCode::kUnsupportedVersion, ErrorCode::kInternal,    ErrorCode::kUnauthenticated,
    ErrorCode::kMethodNotAllowed,   ErrorCode::kUnsupportedMediaType};

std::string_view ToString(ErrorCode code);
// The one table from an error code to what each boundary reports:
//   code                  HTTP  exit
//   invalid_argument      400   2    bad input: the message names the field
//   not_found             404   2    a named file, experiment or evaluation does not exist
//   failed_precondition   409   3
//   resource_exhausted    429   4
//   unavailable           503   5
//   deadline_exceeded     504   7
//   unsupported_version   502   6
//   internal              500   1
//   unauthenticated       401   2
//   method_not_allowed    405   2
//   unsupported_media_type 415  2
int HttpStatus(ErrorCode code);
int ExitCode(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

// A number as a person writes it: the shortest text that reads back as the same double
// (600, 0.01, 1e-07), not std::to_string's fixed six decimals.
std::string FormatNumber(double v);

[[noreturn]] inline void ThrowInvalid(const std::string& message) {
  throw Error(ErrorCode::kInvalidArgument, message);
}

}  // namespace evogait
