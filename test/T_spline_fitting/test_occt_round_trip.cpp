// The STEP and IGES files read back by OpenCASCADE: one face per patch, a valid shape, one sewn
// shell per component (closed ones without free edges, open ones with free edges exactly on the
// boundary), surfaces equal to our patches (1000 random points, 1e-9 of the diagonal, poles bit
// for bit) and no gap across shared edges.
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>
#include <CGAL/T_spline_fitting/IO/write_IGES.h>
#include <CGAL/T_spline_fitting/IO/write_STEP.h>

#include "patch_complex_fixtures.h"
#include "test_support.h"

#include <BRepCheck_Analyzer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_CheckIterator.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <XSControl_WorkSession.hxx>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace IO = CGAL::T_spline_fitting::IO;
using tsf_test::Patch_complex;
using tsf_test::Point;

namespace {

struct Fixture
{
  std::string name;
  Patch_complex complex;
  std::size_t shells;
};

const std::vector<Fixture>& fixtures()
{
  static const std::vector<Fixture> all = {
      {"cube", tsf_test::cube_complex(2), 1},
      {"t_junction", tsf_test::t_junction_complex(), 1},
      {"torus", tsf_test::torus_complex(6, 4, 3., 1.), 1},
      {"disk", tsf_test::disk_complex(3), 1},
      {"cube_and_torus", tsf_test::united(tsf_test::cube_complex(1), tsf_test::torus_complex(4, 3, 3., 1.), {{12., 0., 0.}}), 2}};
  return all;
}

enum Format { STEP, IGES };

struct Read_back
{
  TopoDS_Shape shape;
  int roots = 0;
  bool load_clean = false; ///< no fail and no warning while loading the file
};

Read_back read_back(const std::string& path, Format format)
{
  // The readers' statistics on stdout would only clutter the test log.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  Read_back r;
  auto read = [&](auto& reader) {
    if(reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      return;
    r.load_clean = reader.WS()->ModelCheckList().IsEmpty(Standard_False);
    r.roots = reader.NbRootsForTransfer();
    reader.TransferRoots();
    r.shape = reader.OneShape();
  };
  if(format == STEP)
  {
    STEPControl_Reader reader;
    read(reader);
  }
  else
  {
    IGESControl_Controller::Init();
    IGESControl_Reader reader;
    read(reader);
  }
  return r;
}

double distance(const gp_Pnt& a, const Point& b) { return std::sqrt(a.SquareDistance(gp_Pnt(b[0], b[1], b[2]))); }

class Occt_round_trip : public ::testing::TestWithParam<std::tuple<std::size_t, Format>>
{
};

} // namespace

TEST_P(Occt_round_trip, ShellsFacesEdgesAndSurfaces)
{
  const Fixture& fixture = fixtures()[std::get<0>(GetParam())];
  const Format format = std::get<1>(GetParam());
  const Patch_complex& c = fixture.complex;
  const std::vector<IO::internal::Patch_complex_shell> our_shells = IO::internal::patch_complex_shells(c);
  const double diagonal = IO::internal::patch_complex_scale(c).bbox_diagonal, tolerance = 1e-9 * diagonal;

  const std::string path = tsf_test::scratch_dir() + "/" + fixture.name + (format == STEP ? ".step" : ".iges");
  std::string message;
  ASSERT_TRUE(format == STEP ? IO::write_STEP(path, c, message) : IO::write_IGES(path, c, message)) << message;
  const Read_back r = read_back(path, format);
  ASSERT_FALSE(r.shape.IsNull());
  EXPECT_EQ(r.roots, 1);
  EXPECT_TRUE(r.load_clean) << "OpenCASCADE reported problems while loading " << path;
  EXPECT_TRUE(BRepCheck_Analyzer(r.shape).IsValid());

  // Topology: faces, shells, free and shared edges.
  TopTools_IndexedMapOfShape faces, shells;
  TopExp::MapShapes(r.shape, TopAbs_FACE, faces);
  TopExp::MapShapes(r.shape, TopAbs_SHELL, shells);
  ASSERT_EQ(std::size_t(faces.Extent()), c.faces.size());
  ASSERT_EQ(std::size_t(shells.Extent()), fixture.shells);
  std::size_t closed_shells = 0;
  for(int i = 1; i <= shells.Extent(); ++i)
    closed_shells += BRep_Tool::IsClosed(shells(i)) ? 1 : 0;
  EXPECT_EQ(closed_shells, std::size_t(std::count_if(our_shells.begin(), our_shells.end(), [](const auto& s) { return s.closed; })));

  TopTools_IndexedDataMapOfShapeListOfShape faces_of_edge;
  TopExp::MapShapesAndAncestors(r.shape, TopAbs_EDGE, TopAbs_FACE, faces_of_edge);
  EXPECT_EQ(std::size_t(faces_of_edge.Extent()), c.edges.size());
  std::vector<Point> our_boundary_midpoints;
  {
    std::vector<int> uses(c.edges.size(), 0);
    for(const Patch_complex::Face& f : c.faces)
      for(const Patch_complex::Oriented_edge& oe : f.loop)
        ++uses[oe.edge];
    for(std::size_t e = 0; e < c.edges.size(); ++e)
      if(uses[e] == 1)
        our_boundary_midpoints.push_back(tsf_test::evaluate(c.edges[e].curve, 0.5));
  }
  std::size_t free_edges = 0, shared_edges = 0;
  double max_gap = 0.;
  for(int i = 1; i <= faces_of_edge.Extent(); ++i)
  {
    const TopoDS_Edge edge = TopoDS::Edge(faces_of_edge.FindKey(i));
    const TopTools_ListOfShape& incident = faces_of_edge(i);
    ASSERT_LE(incident.Extent(), 2);
    double first, last;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
    ASSERT_FALSE(curve.IsNull());
    if(incident.Extent() == 1)
    {
      // A free edge must be one of our boundary edges.
      ++free_edges;
      const gp_Pnt mid = curve->Value(0.5 * (first + last));
      double nearest = HUGE_VAL;
      for(const Point& p : our_boundary_midpoints)
        nearest = (std::min)(nearest, distance(mid, p));
      EXPECT_LE(nearest, tolerance) << "a free edge that is not on the boundary";
      continue;
    }
    // G0: both faces, evaluated along their pcurves, meet each other and the edge curve.
    ++shared_edges;
    const TopoDS_Face f0 = TopoDS::Face(incident.First()), f1 = TopoDS::Face(incident.Last());
    double a0, b0, a1, b1;
    const Handle(Geom2d_Curve) p0 = BRep_Tool::CurveOnSurface(edge, f0, a0, b0), p1 = BRep_Tool::CurveOnSurface(edge, f1, a1, b1);
    ASSERT_FALSE(p0.IsNull() || p1.IsNull());
    const Handle(Geom_Surface) s0 = BRep_Tool::Surface(f0), s1 = BRep_Tool::Surface(f1);
    for(int k = 0; k <= 10; ++k)
    {
      const double t = first + (last - first) * k / 10.;
      const gp_Pnt q = curve->Value(t), q0 = s0->Value(p0->Value(t).X(), p0->Value(t).Y()),
                   q1 = s1->Value(p1->Value(t).X(), p1->Value(t).Y());
      max_gap = (std::max)({max_gap, q0.Distance(q1), q.Distance(q0), q.Distance(q1)});
    }
  }
  EXPECT_EQ(free_edges, tsf_test::boundary_edge_count(c));
  EXPECT_EQ(shared_edges, c.edges.size() - free_edges);
  EXPECT_LE(max_gap, tolerance);

  // Surfaces: each face is one of our patches, pole for pole, over [0, 1]^2.
  std::vector<Handle(Geom_Surface)> surface_of_patch(c.faces.size());
  for(int i = 1; i <= faces.Extent(); ++i)
  {
    const TopoDS_Face face = TopoDS::Face(faces(i));
    EXPECT_EQ(face.Orientation(), TopAbs_FORWARD);
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    const Handle(Geom_BSplineSurface) bspline = Handle(Geom_BSplineSurface)::DownCast(surface);
    ASSERT_FALSE(bspline.IsNull());
    ASSERT_EQ(bspline->NbUPoles(), 4);
    ASSERT_EQ(bspline->NbVPoles(), 4);
    EXPECT_EQ(bspline->UDegree(), 3);
    EXPECT_EQ(bspline->VDegree(), 3);
    EXPECT_FALSE(bspline->IsURational() || bspline->IsVRational());
    double u0, u1, v0, v1;
    bspline->Bounds(u0, u1, v0, v1);
    EXPECT_EQ(u0, 0.);
    EXPECT_EQ(u1, 1.);
    EXPECT_EQ(v0, 0.);
    EXPECT_EQ(v1, 1.);
    std::size_t best = 0;
    double best_difference = HUGE_VAL;
    for(std::size_t f = 0; f < c.faces.size(); ++f)
    {
      double difference = 0.;
      for(int j = 0; j < 4; ++j)
        for(int k = 0; k < 4; ++k)
          difference = (std::max)(difference, distance(bspline->Pole(k + 1, j + 1), c.faces[f].control_points[k + 4 * j]));
      if(difference < best_difference)
      {
        best_difference = difference;
        best = f;
      }
    }
    EXPECT_EQ(best_difference, 0.) << "the poles of a face are not exactly the control points of any patch";
    EXPECT_TRUE(surface_of_patch[best].IsNull()) << "two faces on patch " << best;
    surface_of_patch[best] = surface;
  }

  std::mt19937 random(12345);
  std::uniform_real_distribution<double> parameter(0., 1.);
  std::uniform_int_distribution<std::size_t> patch(0, c.faces.size() - 1);
  double max_deviation = 0.;
  for(int k = 0; k < 1000; ++k)
  {
    const std::size_t f = patch(random);
    const double u = parameter(random), v = parameter(random);
    ASSERT_FALSE(surface_of_patch[f].IsNull());
    max_deviation = (std::max)(max_deviation,
                               distance(surface_of_patch[f]->Value(u, v), tsf_test::evaluate(c.faces[f].control_points, u, v)));
  }
  EXPECT_LE(max_deviation, tolerance);

  std::cout << "[ occt     ] " << fixture.name << (format == STEP ? ".step" : ".iges") << ": " << faces.Extent()
            << " faces, " << shells.Extent() << " shells (" << closed_shells << " closed), " << shared_edges
            << " shared / " << free_edges << " free edges, max point deviation " << max_deviation / diagonal
            << ", max G0 gap " << max_gap / diagonal << " (relative to the diagonal)\n";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, Occt_round_trip,
                         ::testing::Combine(::testing::Range(std::size_t(0), fixtures().size()), ::testing::Values(STEP, IGES)),
                         [](const ::testing::TestParamInfo<std::tuple<std::size_t, Format>>& info) {
                           return fixtures()[std::get<0>(info.param)].name +
                                  (std::get<1>(info.param) == STEP ? "_STEP" : "_IGES");
                         });
