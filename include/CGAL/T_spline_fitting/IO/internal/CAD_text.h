// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers, names and dates as the STEP and IGES writers put them in their files: reals in the
// shortest form that reads back to the same double, always with a decimal point (both formats
// tell reals from integers by it), plain ASCII names, and the time of writing.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_CAD_TEXT_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_CAD_TEXT_H

#include <charconv>
#include <ctime>
#include <string>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

/// A finite double as a STEP/IGES real: "1.", "-0.25", "1.5E-07", "2.E+20". std::to_chars gives
/// the shortest text that round-trips (at most max_digits10 digits) and ignores the C locale.
inline std::string format_real(double x)
{
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  std::string s(buffer, r.ptr);
  const std::size_t e = s.find('e');
  const std::string mantissa = s.substr(0, e);
  std::string exponent = e == std::string::npos ? std::string() : "E" + s.substr(e + 1);
  return mantissa.find('.') == std::string::npos ? mantissa + "." + exponent : mantissa + exponent;
}

/// `text` with every character outside printable ASCII replaced by '_': both formats need
/// escapes for anything else, and names are only labels.
inline std::string ascii_text(const std::string& text)
{
  std::string s = text;
  for(char& c : s)
    if(c < 32 || c > 126)
      c = '_';
  return s;
}

/// The file name of a path, without its folders.
inline std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The current UTC time in the given strftime format.
inline std::string utc_time(const char* format)
{
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
#if defined(_WIN32)
  gmtime_s(&parts, &now);
#else
  gmtime_r(&now, &parts);
#endif
  char buffer[64];
  const std::size_t n = std::strftime(buffer, sizeof(buffer), format, &parts);
  return std::string(buffer, n);
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_CAD_TEXT_H
