// Small HTTP helpers of the gateway: the error a handler throws, JSON responses, header
// parsing.
#pragma once

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace evogait::gateway {

inline constexpr const char* kJson = "application/json";
inline constexpr const char* kCsv = "text/csv";

// A response with a status other than 200 and an error message, thrown by the handlers.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

// Never throws on invalid UTF-8 (a query parameter echoed in a message may contain any byte).
std::string Dump(const nlohmann::json& j);
void SendJson(httplib::Response& res, int status, const nlohmann::json& body);
// {"error": message}
void SendError(httplib::Response& res, int status, const std::string& message);

std::string Lower(std::string s);
std::string Trim(const std::string& s);
// The media type of a header value, lower case, without parameters.
std::string MediaType(const std::string& header);
bool ConstantTimeEquals(const std::string& a, const std::string& b);

}  // namespace evogait::gateway
