// The visitors of a field declaration (fields.h): what one `Fields(v, S&)` gives.
//   fields::Read(json, path, s)  strict reading into s (absent keys keep s's values); throws
//                                Error(kInvalidArgument) naming the field by its full path
//   fields::Write(s)             the JSON form, every field written out
//   fields::Check(s, path)       the declared bounds of a value built in code
//   fields::Schema(s, doc)       a JSON Schema (OpenAPI 3.0) with s's values as defaults
//   fields::Rows(s, prefix)      one row per field for the options reference (MarkdownTable)
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "evogait/common/error.h"
#include "evogait/common/fields.h"
#include "evogait/common/json_fields.h"

namespace evogait::fields {

// Checks shared by reading and checking; each throws Error(kInvalidArgument) naming `path`.
void CheckNumber(const std::string& path, double v, const Bounds& b);
void CheckInteger(const std::string& path, long long v, const Bounds& b);
void CheckLength(const std::string& path, std::size_t length, const Bounds& b);
void CheckSize(const std::string& path, std::size_t size, std::size_t min_size);
[[noreturn]] void ThrowOnlyWhen(const std::string& path, std::string_view when);
// Reads an unsigned 64-bit integer: the full range, or any integer >= 0.
void ReadUnsigned(const nlohmann::json& j, std::string_view key, std::string_view path, std::uint64_t& out);
// The keys of an object must be among `allowed`.
void RequireKnownKeys(const nlohmann::json& j, std::string_view path, const std::vector<std::string_view>& allowed);
// The schema keywords of bounds: minimum, maximum, exclusiveMinimum.
void AddBounds(nlohmann::json& schema, const Bounds& b);

// Collects the declared keys (every field, whatever Only says).
class KeyCollector {
 public:
  std::vector<std::string_view> keys;
  template <class T, class... Rest>
  void Number(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Integer(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Unsigned(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Bool(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Text(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Enum(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void NumberList(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void IntegerList(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void EnumList(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Object(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  template <class T, class... Rest>
  void Value(std::string_view key, T&, Rest&&...) { keys.push_back(key); }
  bool Only(bool, std::string_view, std::string_view) { return true; }
};

template <class S>
void Read(const nlohmann::json& j, std::string_view path, S& s);

class Reader {
 public:
  Reader(const nlohmann::json& j, std::string_view path) : j_(j), path_(path) {}

  void Number(std::string_view key, double& x, const Bounds& b, std::string_view) {
    if (!Has(key)) return;
    ReadOptionalNumber(j_, key, path_, x);
    CheckNumber(JoinPath(path_, key), x, b);
  }
  template <class I>
  void Integer(std::string_view key, I& x, const Bounds& b, std::string_view) {
    if (!Has(key)) return;
    long long v = x;
    ReadOptionalInt(j_, key, path_, v);
    CheckInteger(JoinPath(path_, key), v, b);
    x = static_cast<I>(v);
  }
  void Unsigned(std::string_view key, std::uint64_t& x, std::string_view) { ReadUnsigned(j_, key, path_, x); }
  void Bool(std::string_view key, bool& x, std::string_view) { ReadOptionalBool(j_, key, path_, x); }
  void Text(std::string_view key, std::string& x, const Bounds& length, std::string_view) {
    if (!Has(key)) return;
    ReadOptionalString(j_, key, path_, x);
    CheckLength(JoinPath(path_, key), x.size(), length);
  }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, T& x, const Choices<C, N>& choices, std::string_view) {
    if (!Has(key)) return;
    std::string name;
    ReadOptionalString(j_, key, path_, name);
    x = T(ValueOf(choices, name, JoinPath(path_, key)));
  }
  void NumberList(std::string_view key, std::vector<double>& x, const List& l, std::string_view) {
    if (!Has(key)) return;
    ReadOptionalNumberArray(j_, key, path_, x);
    CheckList(JoinPath(path_, key), x, l);
  }
  void IntegerList(std::string_view key, std::vector<int>& x, const List& l, std::string_view) {
    if (!Has(key)) return;
    ReadOptionalIntArray(j_, key, path_, x);
    CheckList(JoinPath(path_, key), x, l);
  }
  template <class T, std::size_t N>
  void EnumList(std::string_view key, std::vector<T>& x, const Choices<T, N>& choices, std::string_view) {
    if (!Has(key)) return;
    const std::string p = JoinPath(path_, key);
    const nlohmann::json& a = j_[std::string(key)];
    if (!a.is_array()) ThrowInvalid(p + ": expected an array of " + ListNames(choices));
    x.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string ip = p + "[" + std::to_string(i) + "]";
      if (!a[i].is_string()) ThrowInvalid(ip + ": expected " + ListNames(choices));
      x.push_back(ValueOf(choices, a[i].get<std::string>(), ip));
    }
  }
  template <class S>
  void Object(std::string_view key, S& s, std::string_view) {
    if (Has(key)) fields::Read(j_[std::string(key)], JoinPath(path_, key), s);
  }
  template <class T, class Codec>
  void Value(std::string_view key, T& x, const Codec&, std::string_view) {
    if (Has(key)) Codec::Read(j_[std::string(key)], JoinPath(path_, key), x);
  }
  bool Only(bool active, std::string_view key, std::string_view when) {
    if (!active && Has(key)) ThrowOnlyWhen(JoinPath(path_, key), when);
    return active;
  }

 private:
  bool Has(std::string_view key) const { return j_.contains(std::string(key)); }
  template <class T>
  static void CheckList(const std::string& p, const std::vector<T>& x, const List& l) {
    CheckSize(p, x.size(), l.min_size);
    for (std::size_t i = 0; i < x.size(); ++i) CheckNumber(p + "[" + std::to_string(i) + "]", x[i], l.items);
  }
  const nlohmann::json& j_;
  std::string path_;
};

// A struct whose JSON form changed may declare, next to its Fields,
//   nlohmann::json UpgradeJson(const nlohmann::json& j, std::string_view path, const S*);
// which Read applies first: it turns what older versions wrote into today's form.
template <class S>
void Read(const nlohmann::json& in, std::string_view path, S& s) {
  nlohmann::json upgraded;
  if constexpr (requires(const S* p) { UpgradeJson(in, path, p); }) upgraded = UpgradeJson(in, path, &s);
  const nlohmann::json& j = upgraded.is_null() ? in : upgraded;
  KeyCollector keys;
  Fields(keys, s);
  RequireKnownKeys(j, path, keys.keys);
  Reader reader(j, path);
  Fields(reader, s);
}

template <class S>
nlohmann::json Write(const S& s);

class Writer {
 public:
  nlohmann::json out = nlohmann::json::object();
  template <class T, class... Rest>
  void Number(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class... Rest>
  void Integer(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class... Rest>
  void Unsigned(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class... Rest>
  void Bool(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class... Rest>
  void Text(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, const T& x, const Choices<C, N>& choices, std::string_view) {
    Put(key, NameOf(choices, C(x)));
  }
  template <class T, class... Rest>
  void NumberList(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, class... Rest>
  void IntegerList(std::string_view key, const T& x, Rest&&...) { Put(key, x); }
  template <class T, std::size_t N>
  void EnumList(std::string_view key, const std::vector<T>& x, const Choices<T, N>& choices, std::string_view) {
    nlohmann::json a = nlohmann::json::array();
    for (const T& v : x) a.push_back(NameOf(choices, v));
    Put(key, a);
  }
  template <class S>
  void Object(std::string_view key, const S& s, std::string_view) { Put(key, fields::Write(s)); }
  template <class T, class Codec>
  void Value(std::string_view key, const T& x, const Codec&, std::string_view) { Put(key, Codec::Write(x)); }
  bool Only(bool active, std::string_view, std::string_view) { return active; }

 private:
  template <class T>
  void Put(std::string_view key, const T& x) { out[std::string(key)] = x; }
};

template <class S>
nlohmann::json Write(const S& s) {
  Writer w;
  Fields(w, const_cast<S&>(s));  // the writer only reads
  return w.out;
}

template <class S>
void Check(const S& s, std::string_view path);

class Checker {
 public:
  explicit Checker(std::string_view path) : path_(path) {}
  void Number(std::string_view key, double x, const Bounds& b, std::string_view) { CheckNumber(P(key), x, b); }
  template <class I>
  void Integer(std::string_view key, I x, const Bounds& b, std::string_view) {
    CheckInteger(P(key), static_cast<long long>(x), b);
  }
  void Unsigned(std::string_view, std::uint64_t, std::string_view) {}
  void Bool(std::string_view, bool, std::string_view) {}
  void Text(std::string_view key, const std::string& x, const Bounds& length, std::string_view) {
    CheckLength(P(key), x.size(), length);
  }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, const T& x, const Choices<C, N>& choices, std::string_view) {
    if (NameOf(choices, C(x)).empty()) {
      if constexpr (std::is_convertible_v<const T&, std::string_view>)
        ThrowUnknownName(P(key), x, ListNames(choices));
      else
        ThrowUnknownName(P(key), "?", ListNames(choices));
    }
  }
  template <class T>
  void NumberList(std::string_view key, const std::vector<T>& x, const List& l, std::string_view) {
    CheckSize(P(key), x.size(), l.min_size);
    for (std::size_t i = 0; i < x.size(); ++i) CheckNumber(P(key) + "[" + std::to_string(i) + "]", x[i], l.items);
  }
  template <class T>
  void IntegerList(std::string_view key, const std::vector<T>& x, const List& l, std::string_view doc) {
    NumberList(key, x, l, doc);
  }
  template <class... Rest>
  void EnumList(std::string_view, Rest&&...) {}
  template <class S>
  void Object(std::string_view key, const S& s, std::string_view) { fields::Check(s, P(key)); }
  template <class... Rest>
  void Value(std::string_view, Rest&&...) {}  // checked by its owner
  bool Only(bool active, std::string_view, std::string_view) { return active; }

 private:
  std::string P(std::string_view key) const { return JoinPath(path_, key); }
  std::string path_;
};

template <class S>
void Check(const S& s, std::string_view path) {
  Checker c(path);
  Fields(c, const_cast<S&>(s));  // the checker only reads
}

template <class S>
nlohmann::json Schema(const S& s, std::string_view doc);

class SchemaWriter {
 public:
  nlohmann::json properties = nlohmann::json::object();

  void Number(std::string_view key, double x, const Bounds& b, std::string_view doc) {
    nlohmann::json p = {{"type", "number"}, {"default", x}};
    AddBounds(p, b);
    Put(key, p, doc);
  }
  template <class I>
  void Integer(std::string_view key, I x, const Bounds& b, std::string_view doc) {
    nlohmann::json p = {{"type", "integer"}, {"default", x}};
    AddBounds(p, b);
    Put(key, p, doc);
  }
  void Unsigned(std::string_view key, std::uint64_t x, std::string_view doc) {
    Put(key, {{"type", "integer"}, {"minimum", 0}, {"default", x}}, doc);
  }
  void Bool(std::string_view key, bool x, std::string_view doc) { Put(key, {{"type", "boolean"}, {"default", x}}, doc); }
  void Text(std::string_view key, const std::string& x, const Bounds& length, std::string_view doc) {
    nlohmann::json p = {{"type", "string"}, {"default", x}};
    if (length.lo > 0) p["minLength"] = static_cast<long long>(length.lo);
    if (length.hi < std::numeric_limits<double>::infinity()) p["maxLength"] = static_cast<long long>(length.hi);
    Put(key, p, doc);
  }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, const T& x, const Choices<C, N>& choices, std::string_view doc) {
    Put(key, {{"type", "string"}, {"enum", Names(choices)}, {"default", NameOf(choices, C(x))}}, doc);
  }
  template <class T>
  void NumberList(std::string_view key, const std::vector<T>& x, const List& l, std::string_view doc) {
    nlohmann::json items = {{"type", std::is_integral_v<T> ? "integer" : "number"}};
    AddBounds(items, l.items);
    nlohmann::json p = {{"type", "array"}, {"items", items}, {"default", x}};
    if (l.min_size > 0) p["minItems"] = l.min_size;
    Put(key, p, doc);
  }
  template <class T>
  void IntegerList(std::string_view key, const std::vector<T>& x, const List& l, std::string_view doc) {
    NumberList(key, x, l, doc);
  }
  template <class T, std::size_t N>
  void EnumList(std::string_view key, const std::vector<T>& x, const Choices<T, N>& choices, std::string_view doc) {
    nlohmann::json d = nlohmann::json::array();
    for (const T& v : x) d.push_back(NameOf(choices, v));
    Put(key, {{"type", "array"}, {"items", {{"type", "string"}, {"enum", Names(choices)}}}, {"default", d}}, doc);
  }
  template <class S>
  void Object(std::string_view key, const S& s, std::string_view doc) { Put(key, fields::Schema(s, ""), doc); }
  template <class T, class Codec>
  void Value(std::string_view key, const T& x, const Codec&, std::string_view doc) { Put(key, Codec::Schema(x), doc); }
  bool Only(bool, std::string_view, std::string_view when) {
    only_when_ = when;
    return true;
  }

 private:
  template <class C, std::size_t N>
  static nlohmann::json Names(const Choices<C, N>& choices) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& c : choices) a.push_back(c.name);
    return a;
  }
  void Put(std::string_view key, nlohmann::json p, std::string_view doc);
  std::string_view only_when_;
};

template <class S>
nlohmann::json Schema(const S& s, std::string_view doc) {
  SchemaWriter w;
  Fields(w, const_cast<S&>(s));  // the schema writer only reads
  nlohmann::json out = {{"type", "object"}, {"additionalProperties", false}, {"properties", w.properties}};
  if (!doc.empty()) out["description"] = std::string(doc);
  return out;
}

// One row of the options reference: the field's full path, its JSON type, default, allowed
// values and meaning.
struct Row {
  std::string path;
  std::string type;
  std::string default_value;
  std::string allowed;
  std::string doc;
};
// The rows of a schema made by Schema(), nested objects flattened into dotted paths.
std::vector<Row> RowsOf(const nlohmann::json& schema, std::string_view prefix);
// A Markdown table of the rows: field, type, default, allowed, meaning.
std::string MarkdownTable(const std::vector<Row>& rows);

}  // namespace evogait::fields
