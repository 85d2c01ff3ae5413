// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Line and token scanning over a file held in memory, with the line number of every token, and
// strict locale-independent number parsing (std::from_chars) that tells a malformed number from
// one that is out of range.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_TEXT_SCANNER_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_TEXT_SCANNER_H

#include <charconv>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

/// Reads a whole file; false if it cannot be opened.
inline bool read_file_to_string(const std::string& file_name, std::string& content)
{
  std::ifstream in(file_name, std::ios::binary);
  if(!in)
    return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  content = ss.str();
  return !in.bad();
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/// Splits `line` into whitespace-separated tokens, dropping everything from `comment` on.
inline void tokenize(std::string_view line, std::vector<std::string_view>& tokens, char comment = '#')
{
  tokens.clear();
  std::size_t i = 0, n = line.size();
  while(i < n)
  {
    while(i < n && is_space(line[i]))
      ++i;
    if(i >= n || line[i] == comment)
      break;
    std::size_t j = i;
    while(j < n && !is_space(line[j]) && line[j] != comment)
      ++j;
    tokens.push_back(line.substr(i, j - i));
    i = j;
  }
}

/// Iterates over the lines of a buffer; line numbers start at 1.
class Line_reader
{
public:
  explicit Line_reader(std::string_view text) : text_(text) {}

  bool next(std::string_view& line)
  {
    if(pos_ >= text_.size())
      return false;
    std::size_t end = text_.find('\n', pos_);
    if(end == std::string_view::npos)
      end = text_.size();
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_number_;
    return true;
  }

  /// The next line that has at least one token (comments removed); false at the end.
  bool next_tokens(std::vector<std::string_view>& tokens, char comment = '#')
  {
    std::string_view line;
    while(next(line))
    {
      tokenize(line, tokens, comment);
      if(!tokens.empty())
        return true;
    }
    tokens.clear();
    return false;
  }

  std::size_t line_number() const { return line_number_; }

private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

enum class Number_status { OK, MALFORMED, OUT_OF_RANGE };

/// Parses a whole token as a double. "nan" and "inf" parse (the checks refuse them later with a
/// location); a finite literal beyond the double range gives OUT_OF_RANGE.
inline Number_status parse_double(std::string_view token, double& value)
{
  if(!token.empty() && token[0] == '+')
    token.remove_prefix(1);
  const char* first = token.data();
  const char* last = token.data() + token.size();
  auto res = std::from_chars(first, last, value);
  if(res.ec == std::errc::result_out_of_range)
  {
    value = (token[0] == '-') ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return Number_status::OUT_OF_RANGE;
  }
  if(res.ec != std::errc() || res.ptr != last)
    return Number_status::MALFORMED;
  return Number_status::OK;
}

/// Parses a whole token as a signed integer.
inline bool parse_integer(std::string_view token, long long& value)
{
  if(!token.empty() && token[0] == '+')
    token.remove_prefix(1);
  const char* last = token.data() + token.size();
  auto res = std::from_chars(token.data(), last, value);
  return res.ec == std::errc() && res.ptr == last;
}

/// A short quote of a token for messages (long garbage is cut).
inline std::string quote(std::string_view token)
{
  std::string s(token.substr(0, 40));
  for(char& c : s)
    if(static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
      c = '?';
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_TEXT_SCANNER_H
