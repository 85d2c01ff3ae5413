// Command line of tspline_fit: the options, their checks and the help text.
#ifndef TSPLINE_FIT_OPTIONS_H
#define TSPLINE_FIT_OPTIONS_H

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace tspline_fit {

enum Exit_code { EXIT_OK = 0, EXIT_USAGE = 1, EXIT_BAD_INPUT = 2, EXIT_NOT_CONVERGED = 3, EXIT_INTERNAL = 4 };

const char* const version = "0.1.0";

struct Options
{
  enum Mode { INFO, LAYOUT_ONLY, CONVERT } mode = CONVERT;
  bool json = false, force = false, quiet = false, flatten_spikes = false;
  double position_tolerance = 0.002, normal_tolerance = 0.1;
  std::size_t max_control_points = 200000;
  std::string input, output;
};

inline void print_help(std::ostream& out)
{
  out << "Usage: tspline_fit INPUT [options]\n"
         "       tspline_fit --info [--json] INPUT\n"
         "       tspline_fit --layout-only INPUT [--output BASE]\n"
         "\n"
         "Converts a triangle mesh (OFF, OBJ, PLY or STL) into a T-spline surface that meets the\n"
         "position and normal tolerances, and writes BASE.step, BASE.iges, BASE.tspline,\n"
         "BASE.report.json, BASE.error.ply and BASE.normal_error.ply. A mesh of several\n"
         "connected components gives one surface with one shell per component.\n"
         "\n"
         "Options:\n"
         "  --position-tolerance X  largest distance between mesh and surface, as a fraction of\n"
         "                          the bounding-box diagonal (default 0.002 = 0.2%)\n"
         "  --normal-tolerance X    largest mean |n_mesh - n_surface| per T-mesh cell (default 0.1)\n"
         "  --max-control-points N  stop refining at N control points (default 200000; per\n"
         "                          connected component); if the tolerances are not met by then,\n"
         "                          exit 3 with the best result\n"
         "  --output BASE           base name of the output files (default: the input's name\n"
         "                          without extension, in the current folder)\n"
         "  --force                 replace existing output files (default: refuse, exit 1)\n"
         "  --flatten-spikes        move every spike of the input (a vertex standing steeply out\n"
         "                          of the plane of its neighbours) onto that plane before the\n"
         "                          conversion; the surface is then measured against the\n"
         "                          flattened mesh (default: keep the input as it is)\n"
         "  --layout-only           stop after the conformal net: write BASE.report.json and\n"
         "                          BASE.layout.svg (a picture of the rectangles)\n"
         "  --info                  check and repair the input, print its facts (size, components,\n"
         "                          genus, boundary loops, manifoldness, orientation, defects,\n"
         "                          repairs) and exit\n"
         "  --json                  with --info: print the facts as JSON on stdout\n"
         "  --quiet                 no progress output on stderr\n"
         "  --help, -h              print this help and exit\n"
         "  --version               print the version and exit\n"
         "\n"
         "Exit codes: 0 success, 1 bad usage, 2 unreadable, refused or unsupported input,\n"
         "3 tolerance not reached (best result still written, the report says so), 4 internal\n"
         "error. Errors are printed on stderr as what, where and what to do.\n";
}

inline bool usage_error(const std::string& what)
{
  std::cerr << "tspline_fit: error: " << what << " Run tspline_fit --help for the options.\n";
  return false;
}

inline bool parse_positive(const std::string& name, const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(value) || value <= 0)
    return usage_error(name + " needs a positive number, not '" + text + "'.");
  return true;
}

/// Returns -1 when the program should go on, otherwise the exit code.
inline int parse_arguments(int argc, char** argv, Options& opt)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  bool info = false, layout = false;
  for(std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if(i + 1 >= args.size())
        return usage_error(a + " needs a value.");
      out = args[++i];
      return true;
    };
    std::string text;
    if(a == "--help" || a == "-h") { print_help(std::cout); return EXIT_OK; }
    if(a == "--version") { std::cout << "tspline_fit " << version << "\n"; return EXIT_OK; }
    if(a == "--info") info = true;
    else if(a == "--json") opt.json = true;
    else if(a == "--layout-only") layout = true;
    else if(a == "--force") opt.force = true;
    else if(a == "--quiet") opt.quiet = true;
    else if(a == "--flatten-spikes") opt.flatten_spikes = true;
    else if(a == "--output") { if(!value(opt.output)) return EXIT_USAGE; }
    else if(a == "--position-tolerance")
    {
      if(!value(text) || !parse_positive(a, text, opt.position_tolerance)) return EXIT_USAGE;
    }
    else if(a == "--normal-tolerance")
    {
      if(!value(text) || !parse_positive(a, text, opt.normal_tolerance)) return EXIT_USAGE;
    }
    else if(a == "--max-control-points")
    {
      double n = 0;
      if(!value(text) || !parse_positive(a, text, n) || n != std::floor(n)) return EXIT_USAGE;
      opt.max_control_points = std::size_t(n);
    }
    else if(!a.empty() && a[0] == '-') { usage_error("unknown option '" + a + "'."); return EXIT_USAGE; }
    else if(opt.input.empty()) opt.input = a;
    else
    {
      usage_error("more than one input file ('" + opt.input + "' and '" + a + "'); give one mesh per run.");
      return EXIT_USAGE;
    }
  }
  if(opt.input.empty()) { usage_error("no input file."); return EXIT_USAGE; }
  if(info && layout) { usage_error("--info and --layout-only exclude each other."); return EXIT_USAGE; }
  if(opt.json && !info) { usage_error("--json only goes with --info."); return EXIT_USAGE; }
  opt.mode = info ? Options::INFO : layout ? Options::LAYOUT_ONLY : Options::CONVERT;
  if(opt.output.empty())
  {
    // The input's name without folder and extension, in the current folder.
    std::string base = opt.input.substr(opt.input.find_last_of("/\\") + 1);
    const std::size_t dot = base.find_last_of('.');
    opt.output = dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
  }
  return -1;
}

} // namespace tspline_fit

#endif // TSPLINE_FIT_OPTIONS_H
