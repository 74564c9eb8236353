// The DDS form of a field declaration (fields.h): OMG IDL structs with one member per field, in
// declaration order, so that the configuration a message carries is typed on the wire and any
// DDS vendor's tools can read it. The members' CDR encoding is written and read by the visitors
// of services/dds (evogait/dds/fields_cdr.h), which walk the same declaration in the same order.
//   fields::Idl(s, "TrialOptions")  the IDL of S, its nested structs first, each named after its
//                                   parent and its key ("TrialOptionsPhysics")
// Types: number -> double, integer -> long long, unsigned -> unsigned long long, bool ->
// boolean, text and enumerations -> string (the JSON name, so that a reordering of the choices
// never changes the meaning of a value), lists -> sequences, nested objects -> structs. A field
// that exists only under a condition (Only) is always a member; the receiver checks it as the
// JSON reader does. A field with a codec of its own (Value) has no IDL form: declaring one in a
// struct sent over DDS does not compile.
#pragma once

#include <string>
#include <string_view>
#include <type_traits>

#include "evogait/common/fields.h"

namespace evogait::fields {

template <class S>
std::string Idl(const S& s, const std::string& name);

class IdlWriter {
 public:
  explicit IdlWriter(std::string name) : name_(std::move(name)) {}
  std::string nested;   // the nested structs' IDL, innermost first
  std::string members;  // this struct's members

  template <class T>
  void Number(std::string_view key, const T&, const Bounds& b, std::string_view doc) {
    Member("double", key, doc, b.Describe());
  }
  template <class T>
  void Integer(std::string_view key, const T&, const Bounds& b, std::string_view doc) {
    Member("long long", key, doc, b.Describe());
  }
  template <class T>
  void Unsigned(std::string_view key, const T&, std::string_view doc) {
    Member("unsigned long long", key, doc, "");
  }
  template <class T>
  void Bool(std::string_view key, const T&, std::string_view doc) {
    Member("boolean", key, doc, "");
  }
  template <class T>
  void Text(std::string_view key, const T&, const Bounds&, std::string_view doc) {
    Member("string", key, doc, "");
  }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, const T&, const Choices<C, N>& choices, std::string_view doc) {
    Member("string", key, doc, ListNames(choices));
  }
  template <class T>
  void NumberList(std::string_view key, const T&, const List& l, std::string_view doc) {
    Member("sequence<double>", key, doc, l.items.Describe());
  }
  template <class T>
  void IntegerList(std::string_view key, const T&, const List& l, std::string_view doc) {
    Member("sequence<long long>", key, doc, l.items.Describe());
  }
  template <class T, class C, std::size_t N>
  void EnumList(std::string_view key, const T&, const Choices<C, N>& choices, std::string_view doc) {
    Member("sequence<string>", key, doc, ListNames(choices));
  }
  template <class S>
  void Object(std::string_view key, const S& s, std::string_view doc) {
    const std::string type = name_ + Camel(key);
    nested.append(fields::Idl(s, type));
    Member(type, key, doc, "");
  }
  template <class T, class Codec>
  void Value(std::string_view, const T&, const Codec&, std::string_view) {
    static_assert(!std::is_same_v<T, T>, "a field with a codec of its own has no IDL form");
  }
  bool Only(bool, std::string_view, std::string_view when) {
    only_when_ = when;
    return true;
  }

 private:
  void Member(std::string_view type, std::string_view key, std::string_view doc, const std::string& allowed);
  static std::string Camel(std::string_view key);
  std::string name_;
  std::string_view only_when_;
};

template <class S>
std::string Idl(const S& s, const std::string& name) {
  IdlWriter w(name);
  Fields(w, const_cast<S&>(s));  // the IDL writer only reads
  std::string out = w.nested;
  out.append("  struct ").append(name).append(" {\n").append(w.members).append("  };\n\n");
  return out;
}

}  // namespace evogait::fields
