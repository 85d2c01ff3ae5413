// tspline_fit: converts a triangle mesh into a T-spline surface (command-line front end of the
// CGAL T_spline_fitting package). This version checks and describes the input (--info).
//
// Exit codes: 0 success, 1 bad usage, 2 unreadable or refused input, 3 tolerance not reached,
// 4 internal error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting.h>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

enum Exit_code { EXIT_OK = 0, EXIT_USAGE = 1, EXIT_BAD_INPUT = 2, EXIT_NOT_CONVERGED = 3, EXIT_INTERNAL = 4 };

const char* const version = "0.1.0";

void print_help(std::ostream& out)
{
  out << "Usage: tspline_fit --info [--json] INPUT\n"
         "\n"
         "Converts a triangle mesh (OFF, OBJ, PLY or STL) into a T-spline surface.\n"
         "This version checks the input and describes it; the conversion follows.\n"
         "\n"
         "Options:\n"
         "  --info        check and repair the input, print its facts (size, components, genus,\n"
         "                boundary loops, manifoldness, orientation, defects, repairs) and exit\n"
         "  --json        with --info: print the facts as JSON on stdout instead of a table\n"
         "  --help, -h    print this help and exit\n"
         "  --version     print the version and exit\n"
         "\n"
         "Exit codes: 0 success, 1 bad usage, 2 unreadable or refused input, 3 tolerance not\n"
         "reached, 4 internal error. Errors are printed on stderr as what, where and what to do.\n";
}

struct Options
{
  bool info = false, json = false;
  std::string input;
};

// Returns -1 when the program should go on, otherwise the exit code.
int parse_arguments(int argc, char** argv, Options& opt)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  for(const std::string& a : args)
  {
    if(a == "--help" || a == "-h") { print_help(std::cout); return EXIT_OK; }
    if(a == "--version") { std::cout << "tspline_fit " << version << "\n"; return EXIT_OK; }
    if(a == "--info") opt.info = true;
    else if(a == "--json") opt.json = true;
    else if(!a.empty() && a[0] == '-')
    {
      std::cerr << "tspline_fit: error: unknown option '" << a << "'. Run tspline_fit --help for the options.\n";
      return EXIT_USAGE;
    }
    else if(opt.input.empty()) opt.input = a;
    else
    {
      std::cerr << "tspline_fit: error: more than one input file ('" << opt.input << "' and '" << a
                << "'). Give one mesh per run.\n";
      return EXIT_USAGE;
    }
  }
  if(opt.input.empty())
  {
    std::cerr << "tspline_fit: error: no input file. Usage: tspline_fit --info [--json] INPUT\n";
    return EXIT_USAGE;
  }
  if(opt.json && !opt.info)
  {
    std::cerr << "tspline_fit: error: --json only goes with --info.\n";
    return EXIT_USAGE;
  }
  if(!opt.info)
  {
    std::cerr << "tspline_fit: error: this version can only check and describe a mesh: add --info.\n";
    return EXIT_USAGE;
  }
  return -1;
}

int run(const Options& opt)
{
  Mesh mesh;
  const TSF::Mesh_check_result result = TSF::read_and_check_mesh(opt.input, mesh);
  if(!result.is_valid())
  {
    const char* kind = result.problem.kind == TSF::Input_problem::UNREADABLE ? "cannot read the input" : "input refused";
    std::cerr << "tspline_fit: " << kind << ": " << result.problem.message() << "\n";
    return EXIT_BAD_INPUT;
  }
  if(opt.json)
    std::cout << to_json(result.facts).dump(2) << "\n";
  else
    std::cout << to_table(result.facts);
  return EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
  Options opt;
  const int code = parse_arguments(argc, argv, opt);
  if(code >= 0)
    return code;
  try
  {
    return run(opt);
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << "tspline_fit: internal error: out of memory. Try a smaller mesh or a machine with more memory.\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "tspline_fit: internal error: " << e.what() << ". Please report this input to the developers.\n";
  }
  return EXIT_INTERNAL;
}
