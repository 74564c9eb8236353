#include <climits>
#include <cctype>
#include <cmath>

#include "evogait/common/error.h"
#include "evogait/common/fields_idl.h"
#include "evogait/common/fields_json.h"

namespace evogait::fields {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out.append("\\|");
    else if (c == '\n') out.push_back(' ');
    else out.push_back(c);
  }
  return out;
}

}  // namespace

bool Bounds::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  return v <= hi;
}

bool Bounds::Bounded() const { return lo > -kInf || hi < kInf; }

std::string Bounds::Describe() const {
  std::string out;
  if (lo > -kInf && hi < kInf) {
    out.append(lo_open ? "(" : "[").append(FormatNumber(lo)).append(", ").append(FormatNumber(hi)).append("]");
  } else if (lo > -kInf) {
    out.append(lo_open ? "> " : ">= ").append(FormatNumber(lo));
  } else if (hi < kInf) {
    out.append("<= ").append(FormatNumber(hi));
  } else {
    out = "any finite number";
  }
  return out;
}

void ThrowUnknownName(std::string_view path, std::string_view name, const std::string& expected) {
  ThrowInvalid(std::string(path) + ": unknown value \"" + std::string(name) + "\" (expected " + expected + ")");
}

void CheckNumber(const std::string& path, double v, const Bounds& b) {
  if (b.Contains(v)) return;
  if (!std::isfinite(v) || !b.Bounded()) {
    std::string m = path;
    m.append(": must be a finite number");
    if (b.Bounded()) m.append(" ").append(b.Describe());
    ThrowInvalid(m);
  }
  if (b.lo > -kInf && b.hi < kInf) ThrowInvalid(path + ": " + FormatNumber(v) + " is outside " + b.Describe());
  ThrowInvalid(path + ": must be " + b.Describe() + " (got " + FormatNumber(v) + ")");
}

void CheckInteger(const std::string& path, long long v, const Bounds& b) {
  const auto d = static_cast<double>(v);
  if (b.Contains(d)) return;
  if (b.lo > -kInf && b.hi < kInf) ThrowInvalid(path + ": must be in " + b.Describe());
  ThrowInvalid(path + ": must be " + b.Describe());
}

void CheckLength(const std::string& path, std::size_t length, const Bounds& b) {
  if (b.Contains(static_cast<double>(length))) return;
  ThrowInvalid(path + ": must be " + FormatNumber(b.lo) + " to " + FormatNumber(b.hi) + " characters");
}

void CheckSize(const std::string& path, std::size_t size, std::size_t min_size) {
  if (size < min_size) ThrowInvalid(path + ": needs at least " + std::to_string(min_size) + (min_size == 1 ? " value" : " values"));
}

void ThrowOnlyWhen(const std::string& path, std::string_view when) {
  ThrowInvalid(path + ": given only when " + std::string(when));
}

void ReadUnsigned(const nlohmann::json& j, std::string_view key, std::string_view path, std::uint64_t& out) {
  auto it = j.find(std::string(key));
  if (it == j.end()) return;
  if (it->is_number_unsigned()) {
    out = it->get<std::uint64_t>();  // the full 64-bit range
    return;
  }
  long long v = 0;
  ReadOptionalInt(j, key, path, v);
  if (v < 0) ThrowInvalid(JoinPath(path, key) + ": must be >= 0");
  out = static_cast<std::uint64_t>(v);
}

void RequireKnownKeys(const nlohmann::json& j, std::string_view path, const std::vector<std::string_view>& allowed) {
  if (!j.is_object())
    ThrowInvalid((path.empty() ? std::string("document") : std::string(path)) + ": expected a JSON object");
  for (const auto& item : j.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || item.key() == a;
    if (!known) ThrowInvalid(JoinPath(path, item.key()) + ": unknown field");
  }
}

void AddBounds(nlohmann::json& schema, const Bounds& b) {
  const bool integral = schema.value("type", "") == "integer";
  auto number = [&](double v) -> nlohmann::json {
    if (integral) return static_cast<long long>(v);
    return v;
  };
  if (b.lo > -kInf) {
    schema["minimum"] = number(b.lo);
    if (b.lo_open) schema["exclusiveMinimum"] = true;
  }
  if (b.hi < kInf) schema["maximum"] = number(b.hi);
}

void SchemaWriter::Put(std::string_view key, nlohmann::json p, std::string_view doc) {
  std::string d(doc);
  if (!only_when_.empty()) {
    if (!d.empty()) d.append(" ");
    d.append("Given only when ").append(only_when_).append(".");
    only_when_ = {};
  }
  if (!d.empty()) p["description"] = d;
  properties[std::string(key)] = std::move(p);
}

std::vector<Row> RowsOf(const nlohmann::json& schema, std::string_view prefix) {
  std::vector<Row> rows;
  if (!schema.contains("properties")) return rows;
  for (const auto& [key, p] : schema["properties"].items()) {
    const std::string path = JoinPath(prefix, key);
    const std::string type = p.value("type", "");
    if (type == "object" && p.contains("properties")) {
      for (auto& r : RowsOf(p, path)) rows.push_back(std::move(r));
      continue;
    }
    Row r;
    r.path = path;
    r.type = type;
    if (type == "array" && p.contains("items")) r.type += " of " + p["items"].value("type", std::string("object"));
    if (p.contains("default")) r.default_value = p["default"].dump();
    const nlohmann::json& limits = type == "array" && p.contains("items") ? p["items"] : p;
    if (limits.contains("enum")) {
      for (const auto& e : limits["enum"]) r.allowed += (r.allowed.empty() ? "" : ", ") + e.get<std::string>();
    } else if (limits.contains("minimum") || limits.contains("maximum")) {
      Bounds b;
      if (limits.contains("minimum")) b.lo = limits["minimum"].get<double>();
      if (limits.contains("maximum")) b.hi = limits["maximum"].get<double>();
      b.lo_open = limits.value("exclusiveMinimum", false);
      r.allowed = b.Describe();
    } else if (p.contains("maxLength")) {
      r.allowed = std::to_string(p.value("minLength", 0)) + " to " + std::to_string(p["maxLength"].get<int>()) + " characters";
    }
    if (p.contains("minItems")) r.allowed += (r.allowed.empty() ? "" : "; ") + std::string("at least ") + std::to_string(p["minItems"].get<int>());
    r.doc = p.value("description", "");
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string MarkdownTable(const std::vector<Row>& rows) {
  std::string out = "| field | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out.append("| `").append(r.path).append("` | ").append(r.type).append(" | ");
    if (!r.default_value.empty()) out.append("`").append(Cell(r.default_value)).append("`");
    out.append(" | ").append(Cell(r.allowed)).append(" | ").append(Cell(r.doc)).append(" |\n");
  }
  return out;
}

void IdlWriter::Member(std::string_view type, std::string_view key, std::string_view doc, const std::string& allowed) {
  members.append("    ").append(type).append(" ").append(key).append(";");
  std::string note(doc);
  if (!allowed.empty()) note.append(" Allowed: ").append(allowed).append(".");
  if (!only_when_.empty()) {
    note.append(" Read only when ").append(only_when_).append(".");
    only_when_ = {};
  }
  if (!note.empty()) members.append("  // ").append(note);
  members.append("\n");
}

std::string IdlWriter::Camel(std::string_view key) {
  std::string out;
  bool up = true;
  for (char c : key) {
    if (c == '_') {
      up = true;
      continue;
    }
    out.push_back(up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c);
    up = false;
  }
  return out;
}

}  // namespace evogait::fields
