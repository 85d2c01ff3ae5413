// Helpers shared by the test programs: where the meshes are, scratch files, running the CLI.
#ifndef CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H
#define CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace tsf_test {

inline bool file_exists(const std::string& path)
{
  std::ifstream in(path);
  return bool(in);
}

/// A mesh shipped in the repository (test or example data), or from the workplace's shared
/// folder; "" when it is in neither.
inline std::string find_mesh(const std::string& name)
{
  for(const std::string dir : {TSF_TEST_DATA_DIR, TSF_EXAMPLE_DATA_DIR, TSF_SHARED_MESH_DIR})
    if(file_exists(dir + "/" + name))
      return dir + "/" + name;
  return std::string();
}

/// The scratch folder of a test: one folder per process and test (a parameterized test's
/// "Suite/Name" becomes "Suite_Name").
inline std::string scratch_dir_of(const ::testing::TestInfo& info)
{
  std::string dir = std::string(info.test_suite_name()) + "_" + info.name();
  for(char& c : dir)
    if(c == '/')
      c = '_';
  return std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/tsf_test_" +
         std::to_string(::getpid()) + "_" + dir;
}

/// A fresh scratch folder for the calling test. It is removed when the test passes and kept
/// when it fails, so that its files can be looked at.
inline std::string scratch_dir()
{
  const std::string dir = scratch_dir_of(*::testing::UnitTest::GetInstance()->current_test_info());
  std::error_code error;
  std::filesystem::remove_all(dir, error);
  if(!std::filesystem::create_directories(dir, error))
    ADD_FAILURE() << "cannot create " << dir << ": " << error.message();
  return dir;
}

class Remove_scratch_of_passed_tests : public ::testing::EmptyTestEventListener
{
  void OnTestEnd(const ::testing::TestInfo& info) override
  {
    if(!info.result()->Failed())
    {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_dir_of(info), ignored);
    }
  }
};

// Registered before main() runs the tests, once per test program.
inline const bool scratch_cleanup_registered =
    (::testing::UnitTest::GetInstance()->listeners().Append(new Remove_scratch_of_passed_tests), true);

inline std::string write_file(const std::string& dir, const std::string& name, const std::string& content)
{
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

inline std::string read_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// An OFF torus of revolution (radii R = 2, r = 1) sampled on an nu x nv grid, each quad split in
/// two: a smooth genus-1 mesh of known shape that every stage must handle.
inline std::string torus_off(int nu, int nv)
{
  std::string text = "OFF\n" + std::to_string(nu * nv) + " " + std::to_string(2 * nu * nv) + " 0\n";
  const double pi = 3.14159265358979323846;
  char line[128];
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", (2 + std::cos(v)) * std::cos(u),
                    (2 + std::cos(v)) * std::sin(u), std::sin(v));
      text += line;
    }
  auto id = [&](int i, int j) { return (j % nv) * nu + (i % nu); };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      std::snprintf(line, sizeof line, "3 %d %d %d\n3 %d %d %d\n", id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j),
                    id(i + 1, j + 1), id(i, j + 1));
      text += line;
    }
  return text;
}

struct Command_result
{
  int exit_code = -1;
  std::string out, err;
};

/// Runs a shell command, capturing stdout and stderr separately.
inline Command_result run_command(const std::string& command, const std::string& dir)
{
  const std::string out_file = dir + "/stdout.txt", err_file = dir + "/stderr.txt";
  const int status = std::system((command + " >'" + out_file + "' 2>'" + err_file + "'").c_str());
  Command_result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out_file);
  r.err = read_file(err_file);
  return r;
}

inline std::string tspline_fit() { return std::string(TSF_BIN_DIR) + "/tspline_fit"; }

} // namespace tsf_test

#endif // CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H
