// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the CAD writers create their files: into a temporary file next to the target, renamed
// over it only once everything is written, so a failure never leaves a half-written file; and
// an existing file is replaced only when the caller asked for it.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_FILE_ATOMICALLY_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_FILE_ATOMICALLY_H

#include <filesystem>
#include <fstream>
#include <ostream>
#include <random>
#include <string>
#include <system_error>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

inline bool refuse_existing(const std::string& path, bool overwrite, std::string& message)
{
  std::error_code ec;
  if(overwrite || !std::filesystem::exists(path, ec))
    return false;
  message = "'" + path + "' exists already; pass overwrite(true) to replace it";
  return true;
}

/// Writes what `write(std::ostream&)` produces to `path`. Returns false with a message when
/// `path` exists and `overwrite` is false, or when the file cannot be written.
template <typename Writer>
bool write_file_atomically(const std::string& path, bool overwrite, const Writer& write, std::string& message)
{
  namespace fs = std::filesystem;
  if(refuse_existing(path, overwrite, message))
    return false;
  std::error_code ec;
  std::random_device random;
  std::string temporary;
  do
    temporary = path + ".partial-" + std::to_string(random());
  while(fs::exists(temporary, ec));

  bool written = false;
  {
    std::ofstream out(temporary, std::ios::binary);
    if(!out)
    {
      message = "cannot create '" + temporary + "'; check that the folder exists and is writable";
      return false;
    }
    write(out);
    out.close();
    written = bool(out);
  }
  if(!written)
    message = "writing '" + temporary + "' failed (is the disk full?)";
  // Checked again: the file may have appeared while this one was written.
  else if(!refuse_existing(path, overwrite, message))
  {
    fs::rename(temporary, path, ec);
    if(!ec)
      return true;
    message = "cannot move the finished file to '" + path + "': " + ec.message();
  }
  fs::remove(temporary, ec);
  return false;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_FILE_ATOMICALLY_H
