// Small HTTP helpers of the gateway: JSON responses, header parsing. A handler refuses a
// request by throwing evogait::Error, whose code gives the status (error.h).
#pragma once

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>

namespace evogait::gateway {

inline constexpr const char* kJson = "application/json";
inline constexpr const char* kCsv = "text/csv";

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
