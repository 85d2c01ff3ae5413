// Helpers shared by the test programs: where the meshes are, scratch files, running the CLI.
#ifndef CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H
#define CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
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

/// A fresh scratch folder for the calling test, removed by the OS temp cleanup.
inline std::string scratch_dir()
{
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string dir = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/tsf_test_" +
                    std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name();
  std::string cmd = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
  if(std::system(cmd.c_str()) != 0)
    ADD_FAILURE() << "cannot create " << dir;
  return dir;
}

inline std::string write_file(const std::string& dir, const std::string& name, const std::string& content)
{
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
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
  auto slurp = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

inline std::string tspline_fit() { return std::string(TSF_BIN_DIR) + "/tspline_fit"; }

} // namespace tsf_test

#endif // CGAL_T_SPLINE_FITTING_TEST_SUPPORT_H
