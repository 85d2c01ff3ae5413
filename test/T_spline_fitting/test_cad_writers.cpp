// The STEP and IGES writers without a CAD kernel: they refuse inconsistent complexes with a
// message and write nothing, never overwrite unless asked, and write files whose structure is
// right (one shell model, one entity per face and edge, 80-column IGES records with correct
// pointers, counts, a single root entity and the unit / resolution parameters).
#include <CGAL/T_spline_fitting/IO/internal/CAD_text.h>
#include <CGAL/T_spline_fitting/IO/write_IGES.h>
#include <CGAL/T_spline_fitting/IO/write_STEP.h>

#include "patch_complex_fixtures.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
namespace IO = CGAL::T_spline_fitting::IO;
using tsf_test::Patch_complex;

namespace {

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> files_in(const std::string& dir)
{
  std::vector<std::string> names;
  for(const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

struct Named_complex
{
  std::string name;
  Patch_complex complex;
  std::size_t shells, closed_shells;
};

std::vector<Named_complex> fixtures()
{
  return {{"cube", tsf_test::cube_complex(2), 1, 1},
          {"torus", tsf_test::torus_complex(6, 4, 3., 1.), 1, 1},
          {"disk", tsf_test::disk_complex(3), 1, 0},
          {"t_junction", tsf_test::t_junction_complex(), 1, 0},
          {"cube_and_disk", tsf_test::united(tsf_test::cube_complex(1), tsf_test::disk_complex(2), {{5., 0., 0.}}), 2, 1}};
}

struct Corruption
{
  std::string name;
  std::function<void(Patch_complex&)> apply;
  std::string expected_message;
};

std::vector<Corruption> corruptions()
{
  return {
      {"no faces", [](Patch_complex& c) { c = Patch_complex(); }, "no faces"},
      {"not finite", [](Patch_complex& c) { c.faces[3].control_points[5][1] = std::numeric_limits<double>::quiet_NaN(); },
       "face 3 has a control point that is not a finite number"},
      {"vertex index", [](Patch_complex& c) { c.edges[2].target = 1000; }, "edge 2 refers to vertex 1000"},
      {"curve end", [](Patch_complex& c) { c.edges[4].curve[3][2] += 1e-3; }, "edge 4: its curve does not start and end exactly"},
      {"zero length",
       [](Patch_complex& c) {
         c.vertices.push_back({{9., 9., 9.}});
         Patch_complex::Edge e;
         e.source = e.target = c.vertices.size() - 1;
         e.curve.fill(c.vertices.back());
         c.edges.push_back(e);
       },
       "has zero length"},
      {"unused vertex", [](Patch_complex& c) { c.vertices.push_back({{9., 9., 9.}}); }, "is used by no edge"},
      {"edge index", [](Patch_complex& c) { c.faces[1].loop[2].edge = 777; }, "face 1: loop position 2 refers to edge 777"},
      {"loop not closed", [](Patch_complex& c) { std::swap(c.faces[0].loop[0], c.faces[0].loop[1]); }, "face 0: the loop is not closed"},
      {"unused edge", [](Patch_complex& c) { c.edges.push_back(c.edges[0]); }, "is used by no face"},
      {"three faces on an edge", [](Patch_complex& c) { c.faces.push_back(c.faces[0]); }, "times (a non-manifold edge)"},
      {"flipped face",
       [](Patch_complex& c) {
         std::vector<Patch_complex::Oriented_edge>& loop = c.faces[2].loop;
         std::reverse(loop.begin(), loop.end());
         for(Patch_complex::Oriented_edge& oe : loop)
           oe.forward = !oe.forward;
       },
       "in the same direction by faces"},
      {"side off the patch", [](Patch_complex& c) { c.faces[5].control_points[1][0] += 0.01; },
       "face 5: edge"},
      {"mirrored patch",
       [](Patch_complex& c) {
         Patch_complex::Face& f = c.faces[0];
         for(int j = 0; j < 4; ++j) // the patch mirrored in u: its loop now runs clockwise
           for(int i = 0; i < 2; ++i)
             std::swap(f.control_points[i + 4 * j], f.control_points[3 - i + 4 * j]);
       },
       "face 0: "},
  };
}

// --- STEP text --------------------------------------------------------------------------------

// Entities of the DATA section: id -> (type, parameters).
std::map<int, std::pair<std::string, std::string>> STEP_entities(const std::string& text)
{
  std::map<int, std::pair<std::string, std::string>> entities;
  const std::regex entity(R"(#(\d+)=([A-Z_0-9]*)(\(.*\));)");
  std::istringstream in(text.substr(text.find("DATA;")));
  std::string line;
  while(std::getline(in, line))
  {
    std::smatch m;
    if(std::regex_match(line, m, entity))
      entities[std::stoi(m[1])] = {m[2].str().empty() ? "complex" : m[2].str(), m[3].str()};
  }
  return entities;
}

std::size_t count_type(const std::map<int, std::pair<std::string, std::string>>& entities, const std::string& type)
{
  return std::count_if(entities.begin(), entities.end(), [&](const auto& e) { return e.second.first == type; });
}

// --- IGES text --------------------------------------------------------------------------------

struct IGES_entity
{
  int type = 0, pd = 0, lines = 0, form = 0, de = 0;
  std::string status;
  std::vector<std::string> parameters; ///< from the P section, the entity type first
};

struct IGES_file
{
  std::vector<std::string> records, global;
  std::vector<IGES_entity> entities;
};

int field(const std::string& record, int column)
{
  return std::atoi(record.substr(column, 8).c_str());
}

// Splits free-format parameters at ',' and ';', skipping over Hollerith strings.
std::vector<std::string> split_parameters(const std::string& data)
{
  std::vector<std::string> tokens;
  std::string token;
  for(std::size_t i = 0; i < data.size(); ++i)
  {
    const char ch = data[i];
    if(ch == 'H' && !token.empty() && std::all_of(token.begin(), token.end(), [](char d) { return d >= '0' && d <= '9'; }))
    {
      const std::size_t n = std::stoul(token);
      token += data.substr(i, n + 1);
      i += n;
    }
    else if(ch == ',' || ch == ';')
    {
      tokens.push_back(token);
      token.clear();
      if(ch == ';')
        break;
    }
    else if(ch != ' ')
      token += ch;
  }
  return tokens;
}

IGES_file parse_IGES(const std::string& text)
{
  IGES_file file;
  std::istringstream in(text);
  std::string line, global, directory;
  std::map<int, std::string> parameter_data; // DE pointer -> concatenated data
  while(std::getline(in, line))
  {
    file.records.push_back(line);
    if(line.size() != 80)
      continue;
    if(line[72] == 'G')
      global += line.substr(0, 72);
    else if(line[72] == 'D')
      directory += line.substr(0, 72);
    else if(line[72] == 'P')
      parameter_data[std::atoi(line.substr(65, 7).c_str())] += line.substr(0, 64);
  }
  file.global = split_parameters(global);
  for(std::size_t k = 0; k + 144 <= directory.size(); k += 144)
  {
    IGES_entity e;
    const std::string first = directory.substr(k, 72), second = directory.substr(k + 72, 72);
    e.type = field(first, 0);
    e.pd = field(first, 8);
    e.status = first.substr(64, 8);
    e.lines = field(second, 24);
    e.form = field(second, 32);
    e.de = int(k / 72) + 1;
    e.parameters = split_parameters(parameter_data[e.de]);
    file.entities.push_back(e);
  }
  return file;
}

} // namespace

TEST(CadText, RealsRoundTripAndHaveADecimalPoint)
{
  for(double x : {0., -0., 1., -3., 0.1, 1. / 3., 2. / 3. * 1e-7, 1e22, 1.5e300, 5e-324, 123456789.125,
                  std::nextafter(1., 2.)})
  {
    const std::string s = IO::internal::format_real(x);
    EXPECT_NE(s.find('.'), std::string::npos) << s;
    EXPECT_EQ(s.find('e'), std::string::npos) << s;
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    EXPECT_LE(s.size(), 25u) << s;
  }
  EXPECT_EQ(IO::internal::format_real(1.), "1.");
  EXPECT_EQ(IO::internal::format_real(1e-7), "1.E-07");
  EXPECT_EQ(IO::internal::format_real(-2.5), "-2.5");
}

TEST(ValidatePatchComplex, AcceptsTheFixtures)
{
  for(const Named_complex& f : fixtures())
  {
    std::string message;
    EXPECT_TRUE(IO::internal::validate_patch_complex(f.complex, message)) << f.name << ": " << message;
    const std::vector<IO::internal::Patch_complex_shell> shells = IO::internal::patch_complex_shells(f.complex);
    EXPECT_EQ(shells.size(), f.shells) << f.name;
    EXPECT_EQ(std::size_t(std::count_if(shells.begin(), shells.end(), [](const auto& s) { return s.closed; })),
              f.closed_shells)
        << f.name;
  }
}

TEST(ValidatePatchComplex, ChecksTheSplitSideAtATJunction)
{
  const Patch_complex c = tsf_test::t_junction_complex();
  // Face 0 (A) runs along its side u = 1 through two edges, the left sides of B and C.
  ASSERT_EQ(c.faces[0].loop.size(), 5u);
  const std::size_t lower = c.faces[0].loop[1].edge, upper = c.faces[0].loop[2].edge;
  ASSERT_EQ(c.edges[lower].target, c.edges[upper].source) << "the two pieces meet at the T-vertex";
  std::string message;
  ASSERT_TRUE(IO::internal::validate_patch_complex(c, message)) << message;

  Patch_complex bent = c; // an inner control point of the lower piece moved off A's side
  bent.edges[lower].curve[1][2] += 1e-6;
  EXPECT_FALSE(IO::internal::validate_patch_complex(bent, message));
  EXPECT_NE(message.find("face 0: edge " + std::to_string(lower) + " (loop position 1) is not the next piece of the side u = 1"),
            std::string::npos)
      << message;

  Patch_complex slid = c; // the T-vertex slid along A's side: the pieces no longer match B and C
  const std::size_t t_vertex = slid.edges[lower].target;
  slid.vertices[t_vertex][1] += 0.1;
  for(Patch_complex::Edge& e : slid.edges)
  {
    if(e.source == t_vertex)
      e.curve[0] = slid.vertices[t_vertex];
    if(e.target == t_vertex)
      e.curve[3] = slid.vertices[t_vertex];
  }
  EXPECT_FALSE(IO::internal::validate_patch_complex(slid, message));
  EXPECT_NE(message.find("is not the next piece of the side"), std::string::npos) << message;
}

TEST(CadWriters, RefuseInconsistentComplexesAndWriteNothing)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const Corruption& corruption : corruptions())
  {
    SCOPED_TRACE(corruption.name);
    Patch_complex c = tsf_test::cube_complex(1);
    corruption.apply(c);
    std::string step_message, iges_message, stream_message;
    EXPECT_FALSE(IO::write_STEP(dir + "/out.step", c, step_message));
    EXPECT_FALSE(IO::write_IGES(dir + "/out.iges", c, iges_message));
    EXPECT_NE(step_message.find(corruption.expected_message), std::string::npos) << step_message;
    EXPECT_EQ(iges_message, step_message);
    std::ostringstream stream;
    EXPECT_FALSE(IO::write_STEP(stream, c, stream_message));
    EXPECT_FALSE(IO::write_IGES(stream, c));
    EXPECT_EQ(stream_message, step_message);
    EXPECT_TRUE(stream.str().empty());
    EXPECT_TRUE(files_in(dir).empty()) << "a refused complex left a file behind";
  }
}

TEST(CadWriters, NeverOverwriteUnlessAsked)
{
  const std::string dir = tsf_test::scratch_dir();
  const Patch_complex cube = tsf_test::cube_complex(1), disk = tsf_test::disk_complex(2);
  for(const std::string& name : {std::string("surface.step"), std::string("surface.iges")})
  {
    SCOPED_TRACE(name);
    const bool is_step = name.find(".step") != std::string::npos;
    auto write = [&](const Patch_complex& c, std::string& message, bool overwrite) {
      const std::string path = dir + "/" + name;
      return is_step ? IO::write_STEP(path, c, message, TSF::parameters::overwrite(overwrite))
                     : IO::write_IGES(path, c, message, TSF::parameters::overwrite(overwrite));
    };
    const std::string precious = tsf_test::write_file(dir, name, "a file of the user\n");
    std::string message;
    EXPECT_FALSE(write(cube, message, false));
    EXPECT_NE(message.find("exists already"), std::string::npos) << message;
    EXPECT_NE(message.find("overwrite(true)"), std::string::npos) << message;
    EXPECT_EQ(slurp(precious), "a file of the user\n");
    EXPECT_FALSE(is_step ? IO::write_STEP(precious, cube) : IO::write_IGES(precious, cube)) << "the default is no overwrite";
    EXPECT_EQ(slurp(precious), "a file of the user\n");

    EXPECT_TRUE(write(cube, message, true)) << message;
    const std::string first = slurp(precious);
    EXPECT_NE(first.find(is_step ? "ISO-10303-21;" : "T0000001\n"), std::string::npos);
    EXPECT_TRUE(write(disk, message, true)) << message;
    EXPECT_NE(slurp(precious), first);
    // A refused complex leaves the existing file as it was, even with overwrite(true).
    Patch_complex broken = disk;
    broken.edges[0].source = 99;
    const std::string before = slurp(precious);
    EXPECT_FALSE(write(broken, message, true));
    EXPECT_EQ(slurp(precious), before);
  }
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"surface.iges", "surface.step"})) << "no temporary file is left";
}

TEST(CadWriters, ReportAnUnwritableFolder)
{
  const std::string dir = tsf_test::scratch_dir();
  std::string message;
  EXPECT_FALSE(IO::write_STEP(dir + "/no/such/folder/a.step", tsf_test::cube_complex(1), message));
  EXPECT_NE(message.find("cannot create"), std::string::npos) << message;
  EXPECT_TRUE(files_in(dir).empty());
}

TEST(WriteSTEP, OneShellModelOneEntityPerFaceAndEdge)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const Named_complex& f : fixtures())
  {
    SCOPED_TRACE(f.name);
    const Patch_complex& c = f.complex;
    std::string message;
    ASSERT_TRUE(IO::write_STEP(dir + "/" + f.name + ".step", c, message)) << message;
    const std::string text = slurp(dir + "/" + f.name + ".step");
    EXPECT_EQ(text.rfind("ISO-10303-21;\nHEADER;\n", 0), 0u);
    EXPECT_NE(text.find("FILE_SCHEMA(('AUTOMOTIVE_DESIGN"), std::string::npos);
    EXPECT_NE(text.find("FILE_NAME('" + f.name + ".step','20"), std::string::npos);
    EXPECT_NE(text.find("'CGAL T_spline_fitting'"), std::string::npos);
    EXPECT_NE(text.find("SI_UNIT(.MILLI.,.METRE.)"), std::string::npos);
    EXPECT_EQ(text.substr(text.size() - 26), "ENDSEC;\nEND-ISO-10303-21;\n");

    const auto entities = STEP_entities(text);
    EXPECT_EQ(count_type(entities, "SHELL_BASED_SURFACE_MODEL"), 1u);
    EXPECT_EQ(count_type(entities, "MANIFOLD_SURFACE_SHAPE_REPRESENTATION"), 1u);
    EXPECT_EQ(count_type(entities, "SHAPE_DEFINITION_REPRESENTATION"), 1u);
    EXPECT_EQ(count_type(entities, "ADVANCED_FACE"), c.faces.size());
    EXPECT_EQ(count_type(entities, "B_SPLINE_SURFACE_WITH_KNOTS"), c.faces.size());
    EXPECT_EQ(count_type(entities, "EDGE_CURVE"), c.edges.size());
    EXPECT_EQ(count_type(entities, "B_SPLINE_CURVE_WITH_KNOTS"), c.edges.size());
    EXPECT_EQ(count_type(entities, "VERTEX_POINT"), c.vertices.size());
    EXPECT_EQ(count_type(entities, "CLOSED_SHELL"), f.closed_shells);
    EXPECT_EQ(count_type(entities, "OPEN_SHELL"), f.shells - f.closed_shells);

    // Every EDGE_CURVE is used once per face side: shared ones once .T. and once .F.
    std::map<std::string, std::multiset<std::string>> senses;
    const std::regex oriented(R"(\('',\*,\*,(#\d+),(\.[TF]\.)\))");
    for(const auto& e : entities)
    {
      std::smatch m;
      if(e.second.first == "ORIENTED_EDGE" && std::regex_match(e.second.second, m, oriented))
        senses[m[1]].insert(m[2]);
    }
    ASSERT_EQ(senses.size(), c.edges.size());
    const std::size_t boundary = tsf_test::boundary_edge_count(c);
    std::size_t shared = 0;
    for(const auto& s : senses)
      if(s.second.size() == 2)
      {
        ++shared;
        EXPECT_EQ(s.second, (std::multiset<std::string>{".F.", ".T."}));
      }
    EXPECT_EQ(shared, c.edges.size() - boundary);

    // Every coordinate reads back as the same double.
    std::set<double> written;
    const std::regex number(R"([-+]?\d+\.\d*(?:E[-+]?\d+)?)");
    for(const auto& e : entities)
      if(e.second.first == "CARTESIAN_POINT")
        for(std::sregex_iterator it(e.second.second.begin(), e.second.second.end(), number), end; it != end; ++it)
          written.insert(std::strtod(it->str().c_str(), nullptr));
    for(const Patch_complex::Face& face : c.faces)
      for(const tsf_test::Point& p : face.control_points)
        for(double x : p)
          EXPECT_EQ(written.count(x), 1u) << IO::internal::format_real(x);
  }
}

TEST(WriteSTEP, StreamAndFileAgree)
{
  const std::string dir = tsf_test::scratch_dir();
  const Patch_complex c = tsf_test::t_junction_complex();
  std::ostringstream stream;
  ASSERT_TRUE(IO::write_STEP(stream, c));
  ASSERT_TRUE(IO::write_STEP(dir + "/t.step", c));
  auto data = [](const std::string& text) { return text.substr(text.find("DATA;")); };
  // Only the names in the product and the representation differ.
  EXPECT_EQ(STEP_entities(data(stream.str())).size(), STEP_entities(data(slurp(dir + "/t.step"))).size());
  EXPECT_NE(stream.str().find("PRODUCT('T-spline surface'"), std::string::npos);
}

TEST(WriteIGES, FixedColumnsPointersCountsAndOneRoot)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const Named_complex& f : fixtures())
  {
    SCOPED_TRACE(f.name);
    const Patch_complex& c = f.complex;
    std::string message;
    ASSERT_TRUE(IO::write_IGES(dir + "/" + f.name + ".iges", c, message)) << message;
    const IGES_file file = parse_IGES(slurp(dir + "/" + f.name + ".iges"));

    // 80 columns, sections in order, each numbered from 1, and the Terminate counts.
    std::map<char, int> count;
    std::string order;
    for(const std::string& r : file.records)
    {
      ASSERT_EQ(r.size(), 80u) << r;
      const char section = r[72];
      if(order.empty() || order.back() != section)
        order += section;
      EXPECT_EQ(std::atoi(r.substr(73).c_str()), ++count[section]) << r;
    }
    EXPECT_EQ(order, "SGDPT");
    char terminate[64];
    std::snprintf(terminate, sizeof(terminate), "S%7dG%7dD%7dP%7d", count['S'], count['G'], count['D'], count['P']);
    EXPECT_EQ(file.records.back(), std::string(terminate) + std::string(40, ' ') + "T0000001");

    // Global section: 26 parameters; 14 unit flag mm, 15 unit name, 19 resolution, 23 IGES 5.3.
    ASSERT_EQ(file.global.size(), 26u);
    EXPECT_EQ(file.global[0], "1H,");
    EXPECT_EQ(file.global[1], "1H;");
    EXPECT_EQ(file.global[13], "2");
    EXPECT_EQ(file.global[14], "2HMM");
    EXPECT_GT(std::strtod(file.global[18].c_str(), nullptr), 0.);
    EXPECT_GT(std::strtod(file.global[19].c_str(), nullptr), 0.);
    EXPECT_EQ(file.global[22], "11");
    EXPECT_EQ(file.global[17].substr(0, 5), "15H20");

    // Directory: parameter pointers and line counts match the P section; one root.
    std::map<int, int> entities_of_type;
    int roots = 0, next_pd = 1;
    const IGES_entity* root = nullptr;
    for(const IGES_entity& e : file.entities)
    {
      ++entities_of_type[e.type];
      EXPECT_EQ(e.pd, next_pd) << "entity at DE " << e.de;
      next_pd += e.lines;
      ASSERT_FALSE(e.parameters.empty());
      EXPECT_EQ(e.parameters[0], std::to_string(e.type));
      EXPECT_TRUE(e.status == "00000000" || e.status == "00010000") << e.status;
      if(e.status.substr(2, 2) == "00")
      {
        ++roots;
        root = &e;
      }
    }
    EXPECT_EQ(next_pd - 1, count['P']);
    EXPECT_EQ(roots, 1);
    ASSERT_NE(root, nullptr);
    EXPECT_EQ(root->type, f.shells == 1 ? 514 : 402);
    EXPECT_EQ(entities_of_type[128], int(c.faces.size()));
    EXPECT_EQ(entities_of_type[510], int(c.faces.size()));
    EXPECT_EQ(entities_of_type[508], int(c.faces.size()));
    EXPECT_EQ(entities_of_type[126], int(c.edges.size()));
    EXPECT_EQ(entities_of_type[502], 1);
    EXPECT_EQ(entities_of_type[504], 1);
    EXPECT_EQ(entities_of_type[514], int(f.shells));
    int closed = 0;
    for(const IGES_entity& e : file.entities)
      if(e.type == 514)
        closed += e.form == 1;
    EXPECT_EQ(closed, int(f.closed_shells));

    // Every pointer in a 510, 508, 514 or 402 is the DE of an entity of the right type.
    std::map<int, int> type_at;
    for(const IGES_entity& e : file.entities)
      type_at[e.de] = e.type;
    for(const IGES_entity& e : file.entities)
    {
      const std::vector<std::string>& p = e.parameters;
      if(e.type == 510)
      {
        EXPECT_EQ(type_at[std::stoi(p[1])], 128);
        EXPECT_EQ(type_at[std::stoi(p[4])], 508);
      }
      if(e.type == 508)
      {
        for(std::size_t k = 0; k < std::size_t(std::stoi(p[1])); ++k)
          EXPECT_EQ(type_at[std::stoi(p[3 + 5 * k])], 504);
      }
      if(e.type == 514)
      {
        for(std::size_t k = 0; k < std::size_t(std::stoi(p[1])); ++k)
          EXPECT_EQ(type_at[std::stoi(p[2 + 2 * k])], 510);
      }
      if(e.type == 402)
      {
        for(std::size_t k = 0; k < std::size_t(std::stoi(p[1])); ++k)
          EXPECT_EQ(type_at[std::stoi(p[2 + k])], 514);
      }
      if(e.type == 128)
      {
        EXPECT_EQ(p.size(), 1u + 9 + 16 + 16 + 48 + 4);
      }
    }
  }
}

TEST(CadWriters, FileNamesBecomeAsciiLabels)
{
  const std::string dir = tsf_test::scratch_dir();
  const Patch_complex c = tsf_test::disk_complex(1);
  ASSERT_TRUE(IO::write_STEP(dir + "/o'brien \xC3\xA9.step", c));
  EXPECT_NE(slurp(dir + "/o'brien \xC3\xA9.step").find("FILE_NAME('o''brien __.step',"), std::string::npos);
  ASSERT_TRUE(IO::write_IGES(dir + "/o'brien \xC3\xA9.iges", c));
  const IGES_file file = parse_IGES(slurp(dir + "/o'brien \xC3\xA9.iges"));
  ASSERT_EQ(file.global.size(), 26u);
  EXPECT_EQ(file.global[3], "15Ho'brien __.iges");
}

TEST(CadWriters, ReportAFailedStream)
{
  for(bool step : {true, false})
  {
    std::ostringstream stream;
    stream.setstate(std::ios::badbit);
    std::string message;
    EXPECT_FALSE(step ? IO::write_STEP(stream, tsf_test::cube_complex(1), message)
                      : IO::write_IGES(stream, tsf_test::cube_complex(1), message));
    EXPECT_EQ(message, "the output stream failed");
  }
}
