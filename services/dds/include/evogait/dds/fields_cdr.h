// The CDR encoding of a field declaration (fields.h), member for member as fields::Idl writes
// its IDL: the same declaration walked in the same order, so the generated message type and the
// struct it stands for can never disagree on a member's place or type.
//   ToMsg<M>(s)          the generated message M (idl/evogait_types.idl) holding s
//   FromMsg(m, path, s)  s read back from m: enumeration names checked, then every bound;
//                        throws Error(kInvalidArgument) naming the field by its path
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "evogait/common/fields.h"
#include "evogait/common/fields_json.h"

namespace evogait::dds {

class CdrWriter {
 public:
  explicit CdrWriter(eprosima::fastcdr::Cdr& cdr) : c_(cdr) {}
  template <class... Rest>
  void Number(std::string_view, const double& x, Rest&&...) { c_ << x; }
  template <class I, class... Rest>
  void Integer(std::string_view, const I& x, Rest&&...) { c_ << static_cast<std::int64_t>(x); }
  template <class... Rest>
  void Unsigned(std::string_view, const std::uint64_t& x, Rest&&...) { c_ << x; }
  template <class... Rest>
  void Bool(std::string_view, const bool& x, Rest&&...) { c_ << x; }
  template <class... Rest>
  void Text(std::string_view, const std::string& x, Rest&&...) { c_ << x; }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view, const T& x, const fields::Choices<C, N>& choices, std::string_view) {
    c_ << std::string(fields::NameOf(choices, C(x)));
  }
  template <class... Rest>
  void NumberList(std::string_view, const std::vector<double>& x, Rest&&...) { c_ << x; }
  template <class T, class... Rest>
  void IntegerList(std::string_view, const std::vector<T>& x, Rest&&...) {
    c_ << std::vector<std::int64_t>(x.begin(), x.end());
  }
  template <class T, std::size_t N>
  void EnumList(std::string_view, const std::vector<T>& x, const fields::Choices<T, N>& choices, std::string_view) {
    std::vector<std::string> names;
    for (const T& v : x) names.emplace_back(fields::NameOf(choices, v));
    c_ << names;
  }
  template <class S>
  void Object(std::string_view, const S& s, std::string_view) { Fields(*this, const_cast<S&>(s)); }
  bool Only(bool, std::string_view, std::string_view) { return true; }

 private:
  eprosima::fastcdr::Cdr& c_;
};

class CdrReader {
 public:
  CdrReader(eprosima::fastcdr::Cdr& cdr, std::string_view path) : c_(cdr), path_(path) {}
  template <class... Rest>
  void Number(std::string_view, double& x, Rest&&...) { c_ >> x; }
  template <class I, class... Rest>
  void Integer(std::string_view key, I& x, const fields::Bounds& b, Rest&&...) {
    std::int64_t v = 0;
    c_ >> v;
    fields::CheckInteger(JoinPath(path_, key), v, b);  // before the narrowing
    x = static_cast<I>(v);
  }
  template <class... Rest>
  void Unsigned(std::string_view, std::uint64_t& x, Rest&&...) { c_ >> x; }
  template <class... Rest>
  void Bool(std::string_view, bool& x, Rest&&...) { c_ >> x; }
  template <class... Rest>
  void Text(std::string_view, std::string& x, Rest&&...) { c_ >> x; }
  template <class T, class C, std::size_t N>
  void Enum(std::string_view key, T& x, const fields::Choices<C, N>& choices, std::string_view) {
    std::string name;
    c_ >> name;
    x = T(fields::ValueOf(choices, name, JoinPath(path_, key)));
  }
  template <class... Rest>
  void NumberList(std::string_view, std::vector<double>& x, Rest&&...) { c_ >> x; }
  template <class T, class... Rest>
  void IntegerList(std::string_view key, std::vector<T>& x, const fields::List& l, Rest&&...) {
    std::vector<std::int64_t> v;
    c_ >> v;
    x.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      fields::CheckInteger(JoinPath(path_, key) + "[" + std::to_string(i) + "]", v[i], l.items);
      x.push_back(static_cast<T>(v[i]));
    }
  }
  template <class T, std::size_t N>
  void EnumList(std::string_view key, std::vector<T>& x, const fields::Choices<T, N>& choices, std::string_view) {
    std::vector<std::string> names;
    c_ >> names;
    x.clear();
    for (std::size_t i = 0; i < names.size(); ++i)
      x.push_back(fields::ValueOf(choices, names[i], JoinPath(path_, key) + "[" + std::to_string(i) + "]"));
  }
  template <class S>
  void Object(std::string_view key, S& s, std::string_view) {
    CdrReader inner(c_, JoinPath(path_, key));
    Fields(inner, s);
  }
  bool Only(bool, std::string_view, std::string_view) { return true; }

 private:
  eprosima::fastcdr::Cdr& c_;
  std::string path_;
};

// Writes with `write(Cdr&)` into a buffer, then reads it back with `read(Cdr&)`: the one CDR
// round trip between a core struct and its generated message.
template <class Write, class Read>
void ThroughCdr(Write&& write, Read&& read) {
  eprosima::fastcdr::FastBuffer buffer;
  {
    eprosima::fastcdr::Cdr out(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    write(out);
  }
  eprosima::fastcdr::Cdr in(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  read(in);
}

// s as the generated message M whose IDL fields::Idl(s, ...) wrote.
template <class M, class S>
M ToMsg(const S& s) {
  M m;
  ThroughCdr(
      [&](eprosima::fastcdr::Cdr& out) {
        CdrWriter w(out);
        Fields(w, const_cast<S&>(s));  // the writer only reads
      },
      [&](eprosima::fastcdr::Cdr& in) { m.deserialize(in); });
  return m;
}

// The inverse: s read back from m (its enumeration names and every declared bound checked).
template <class M, class S>
void FromMsg(const M& m, std::string_view path, S& s) {
  ThroughCdr([&](eprosima::fastcdr::Cdr& out) { m.serialize(out); },
             [&](eprosima::fastcdr::Cdr& in) {
               CdrReader r(in, path);
               Fields(r, s);
             });
  fields::Check(s, path);
}

}  // namespace evogait::dds
