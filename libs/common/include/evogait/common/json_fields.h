// Helpers for reading strict JSON objects: every key must be known, every value of the right
// type, and error messages name the offending field with its full path (e.g. "ga.elitism").
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace evogait {

// Throws Error(kInvalidArgument) if `j` is not an object or has a key not in `allowed`.
void RequireObjectWithKeys(const nlohmann::json& j, std::string_view path,
                           std::initializer_list<std::string_view> allowed);

// Typed readers. `path` is the field's full name used in messages. The Optional forms leave
// `out` untouched when the key is absent.
double ReadNumber(const nlohmann::json& j, std::string_view key, std::string_view path);
void ReadOptionalNumber(const nlohmann::json& j, std::string_view key, std::string_view path,
                        double& out);
void ReadOptionalInt(const nlohmann::json& j, std::string_view key, std::string_view path,
                     long long& out);
void ReadOptionalBool(const nlohmann::json& j, std::string_view key, std::string_view path,
                      bool& out);
void ReadOptionalString(const nlohmann::json& j, std::string_view key, std::string_view path,
                        std::string& out);

// Arrays: every element must be a number (an integer for the int form). Absent: unchanged.
void ReadOptionalNumberArray(const nlohmann::json& j, std::string_view key, std::string_view path,
                             std::vector<double>& out);
void ReadOptionalIntArray(const nlohmann::json& j, std::string_view key, std::string_view path,
                          std::vector<int>& out);

// Joins a parent path and a key: JoinPath("", "ga") == "ga", JoinPath("ga", "x") == "ga.x".
std::string JoinPath(std::string_view parent, std::string_view key);

// Parses text as JSON; throws Error(kInvalidArgument) with the parser's position on failure.
nlohmann::json ParseJson(std::string_view text, std::string_view what);

}  // namespace evogait
