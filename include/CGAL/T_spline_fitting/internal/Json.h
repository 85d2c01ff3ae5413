// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A small JSON value (null, bool, number, string, array, object with keys in insertion order),
// a writer with round-trip doubles, and a strict parser, for reports and their tests.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_JSON_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_JSON_H

#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

class Json
{
public:
  enum Type { NUL, BOOL, NUMBER, STRING, ARRAY, OBJECT };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(BOOL), bool_(b) {}
  Json(double d) : type_(NUMBER), number_(d) {}
  Json(int i) : type_(NUMBER), number_(i) {}
  Json(long i) : type_(NUMBER), number_(double(i)) {}
  Json(long long i) : type_(NUMBER), number_(double(i)) {}
  Json(unsigned i) : type_(NUMBER), number_(i) {}
  Json(unsigned long i) : type_(NUMBER), number_(double(i)) {}
  Json(unsigned long long i) : type_(NUMBER), number_(double(i)) {}
  Json(const char* s) : type_(STRING), string_(s) {}
  Json(std::string s) : type_(STRING), string_(std::move(s)) {}

  static Json array() { Json j; j.type_ = ARRAY; return j; }
  static Json object() { Json j; j.type_ = OBJECT; return j; }
  template <typename Range>
  static Json array_of(const Range& r)
  {
    Json j = array();
    for(const auto& x : r)
      j.push_back(Json(x));
    return j;
  }

  Type type() const { return type_; }
  bool is_null() const { return type_ == NUL; }
  bool as_bool() const { check(BOOL); return bool_; }
  double as_number() const { check(NUMBER); return number_; }
  const std::string& as_string() const { check(STRING); return string_; }
  std::size_t size() const { return type_ == ARRAY ? items_.size() : type_ == OBJECT ? members_.size() : 0; }

  void push_back(Json v) { check(ARRAY); items_.push_back(std::move(v)); }
  const Json& operator[](std::size_t i) const { check(ARRAY); return items_.at(i); }

  /// Object member access; inserts a null member when absent.
  Json& operator[](const std::string& key)
  {
    if(type_ == NUL) type_ = OBJECT;
    check(OBJECT);
    for(auto& m : members_)
      if(m.first == key) return m.second;
    members_.emplace_back(key, Json());
    return members_.back().second;
  }
  bool contains(const std::string& key) const
  {
    if(type_ != OBJECT) return false;
    for(const auto& m : members_)
      if(m.first == key) return true;
    return false;
  }
  const Json& at(const std::string& key) const
  {
    check(OBJECT);
    for(const auto& m : members_)
      if(m.first == key) return m.second;
    throw std::out_of_range("JSON object has no key '" + key + "'");
  }
  const std::vector<std::pair<std::string, Json> >& members() const { check(OBJECT); return members_; }

  /// Pretty-printed with `indent` spaces per level (0: one line).
  std::string dump(int indent = 2) const
  {
    std::string out;
    write(out, indent, 0);
    return out;
  }

  static Json parse(std::string_view text)
  {
    std::size_t pos = 0;
    Json j = parse_value(text, pos);
    skip_ws(text, pos);
    if(pos != text.size()) throw std::runtime_error("JSON: trailing characters at offset " + std::to_string(pos));
    return j;
  }

private:
  void check(Type t) const
  {
    if(type_ != t) throw std::runtime_error("JSON value has the wrong type");
  }

  static void write_string(std::string& out, const std::string& s)
  {
    out += '"';
    for(unsigned char c : s)
    {
      switch(c)
      {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        default:
          if(c < 0x20) { char buf[8]; std::snprintf(buf, sizeof buf, "\\u%04x", c); out += buf; }
          else out += char(c);
      }
    }
    out += '"';
  }

  static void write_number(std::string& out, double d)
  {
    if(!std::isfinite(d)) { out += "null"; return; } // JSON has no NaN or infinity
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, d); // shortest round-trip form
    out.append(buf, res.ptr);
  }

  void write(std::string& out, int indent, int level) const
  {
    const std::string nl = indent > 0 ? "\n" : "";
    auto pad = [&](int l) { return std::string(std::size_t(indent * l), ' '); };
    switch(type_)
    {
      case NUL: out += "null"; break;
      case BOOL: out += bool_ ? "true" : "false"; break;
      case NUMBER: write_number(out, number_); break;
      case STRING: write_string(out, string_); break;
      case ARRAY:
      {
        // Arrays of scalars stay on one line: lists of counts read better that way.
        bool flat = true;
        for(const Json& v : items_) flat = flat && v.type_ != ARRAY && v.type_ != OBJECT;
        out += '[';
        for(std::size_t i = 0; i < items_.size(); ++i)
        {
          if(i) out += flat ? ", " : ",";
          if(!flat) out += nl + pad(level + 1);
          items_[i].write(out, indent, level + 1);
        }
        if(!flat && !items_.empty()) out += nl + pad(level);
        out += ']';
        break;
      }
      case OBJECT:
        out += '{';
        for(std::size_t i = 0; i < members_.size(); ++i)
        {
          out += (i ? "," : "") + nl + pad(level + 1);
          write_string(out, members_[i].first);
          out += indent > 0 ? ": " : ":";
          members_[i].second.write(out, indent, level + 1);
        }
        if(!members_.empty()) out += nl + pad(level);
        out += '}';
        break;
    }
  }

  static void skip_ws(std::string_view t, std::size_t& p)
  {
    while(p < t.size() && (t[p] == ' ' || t[p] == '\n' || t[p] == '\r' || t[p] == '\t')) ++p;
  }
  [[noreturn]] static void error(std::size_t p) { throw std::runtime_error("JSON: syntax error at offset " + std::to_string(p)); }

  static std::string parse_string(std::string_view t, std::size_t& p)
  {
    if(p >= t.size() || t[p] != '"') error(p);
    ++p;
    std::string s;
    while(p < t.size() && t[p] != '"')
    {
      char c = t[p++];
      if(c != '\\') { s += c; continue; }
      if(p >= t.size()) error(p);
      char e = t[p++];
      switch(e)
      {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u':
        {
          if(p + 4 > t.size()) error(p);
          unsigned code = 0;
          auto res = std::from_chars(t.data() + p, t.data() + p + 4, code, 16);
          if(res.ptr != t.data() + p + 4) error(p);
          p += 4;
          if(code < 0x80) s += char(code);
          else if(code < 0x800) { s += char(0xC0 | (code >> 6)); s += char(0x80 | (code & 0x3F)); }
          else { s += char(0xE0 | (code >> 12)); s += char(0x80 | ((code >> 6) & 0x3F)); s += char(0x80 | (code & 0x3F)); }
          break;
        }
        default: s += e;
      }
    }
    if(p >= t.size()) error(p);
    ++p;
    return s;
  }

  static Json parse_value(std::string_view t, std::size_t& p)
  {
    skip_ws(t, p);
    if(p >= t.size()) error(p);
    const char c = t[p];
    if(c == '{')
    {
      Json j = object();
      ++p;
      skip_ws(t, p);
      if(p < t.size() && t[p] == '}') { ++p; return j; }
      for(;;)
      {
        skip_ws(t, p);
        std::string key = parse_string(t, p);
        skip_ws(t, p);
        if(p >= t.size() || t[p] != ':') error(p);
        ++p;
        j.members_.emplace_back(std::move(key), parse_value(t, p));
        skip_ws(t, p);
        if(p < t.size() && t[p] == ',') { ++p; continue; }
        if(p < t.size() && t[p] == '}') { ++p; return j; }
        error(p);
      }
    }
    if(c == '[')
    {
      Json j = array();
      ++p;
      skip_ws(t, p);
      if(p < t.size() && t[p] == ']') { ++p; return j; }
      for(;;)
      {
        j.items_.push_back(parse_value(t, p));
        skip_ws(t, p);
        if(p < t.size() && t[p] == ',') { ++p; continue; }
        if(p < t.size() && t[p] == ']') { ++p; return j; }
        error(p);
      }
    }
    if(c == '"') return Json(parse_string(t, p));
    if(t.substr(p, 4) == "true") { p += 4; return Json(true); }
    if(t.substr(p, 5) == "false") { p += 5; return Json(false); }
    if(t.substr(p, 4) == "null") { p += 4; return Json(); }
    double d = 0;
    auto res = std::from_chars(t.data() + p, t.data() + t.size(), d);
    if(res.ec != std::errc() || res.ptr == t.data() + p) error(p);
    p = std::size_t(res.ptr - t.data());
    return Json(d);
  }

  Type type_ = NUL;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json> > members_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_JSON_H
