// cad_check: reads a STEP or IGES file with OpenCASCADE and prints what a CAD system gets from
// it: roots, faces, shells (and how many are closed), edges shared by two faces and free edges,
// whether OpenCASCADE's checker finds the shape valid, and the bounding box. With --distance-to
// MESH it also measures the two-sided distance between the shape, as OpenCASCADE evaluates it
// (its own fine tessellation), and the mesh: a check of our report that shares no code with it.
//
// Usage: cad_check FILE.step|.stp|.iges|.igs [--distance-to MESH]
// Exit codes: 0 read and valid, 1 bad usage, 2 unreadable or no shape, 3 read but not valid.

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <Poly_Triangulation.hxx>
#include <TopLoc_Location.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

std::string lower_extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Reads the file into one shape; `roots` is the number of root entities the reader saw.
bool read_shape(const std::string& path, TopoDS_Shape& shape, int& roots)
{
  const std::string ext = lower_extension(path);
  if(ext == "step" || ext == "stp")
  {
    STEPControl_Reader reader;
    if(reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      return false;
    roots = reader.NbRootsForTransfer();
    reader.TransferRoots();
    shape = reader.OneShape();
  }
  else if(ext == "iges" || ext == "igs")
  {
    IGESControl_Controller::Init();
    IGESControl_Reader reader;
    if(reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      return false;
    roots = reader.NbRootsForTransfer();
    reader.TransferRoots();
    shape = reader.OneShape();
  }
  else
    return false;
  return !shape.IsNull();
}

// The largest distances mesh -> shape and shape -> mesh, the shape tessellated by OpenCASCADE
// with a chord deflection of `deflection` (its nodes are the samples of the shape); false if a
// face has no triangulation.
bool two_sided_distance(const TopoDS_Shape& shape, const Mesh& mesh, double deflection, double& to_shape,
                        K::Point_3& farthest_from_shape, double& to_mesh, K::Point_3& farthest_from_mesh,
                        std::size_t& tessellation_triangles)
{
  BRepMesh_IncrementalMesh(shape, deflection, false, 0.1, true);
  std::vector<K::Triangle_3> triangles;
  std::vector<K::Point_3> nodes;
  TopTools_IndexedMapOfShape shape_faces;
  TopExp::MapShapes(shape, TopAbs_FACE, shape_faces);
  for(int i = 1; i <= shape_faces.Extent(); ++i)
  {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(TopoDS::Face(shape_faces(i)), location);
    if(t.IsNull())
      return false;
    const std::size_t first = nodes.size();
    for(int n = 1; n <= t->NbNodes(); ++n)
    {
      const gp_Pnt p = t->Node(n).Transformed(location.Transformation());
      nodes.emplace_back(p.X(), p.Y(), p.Z());
    }
    for(int k = 1; k <= t->NbTriangles(); ++k)
    {
      int a, b, c;
      t->Triangle(k).Get(a, b, c);
      triangles.emplace_back(nodes[first + std::size_t(a - 1)], nodes[first + std::size_t(b - 1)],
                             nodes[first + std::size_t(c - 1)]);
    }
  }
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<K::Triangle_3>::iterator>>>
      Shape_tree;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> Mesh_tree;
  tessellation_triangles = triangles.size();
  Shape_tree shape_tree(triangles.begin(), triangles.end());
  Mesh_tree mesh_tree(faces(mesh).first, faces(mesh).second, mesh);
  to_shape = to_mesh = 0;
  // The mesh is sampled at its vertices, edge midpoints and face centroids.
  auto to_shape_from = [&](const K::Point_3& p) {
    const double d = std::sqrt(shape_tree.squared_distance(p));
    if(d > to_shape)
    {
      to_shape = d;
      farthest_from_shape = p;
    }
  };
  for(const K::Point_3& p : mesh.points())
    to_shape_from(p);
  for(Mesh::Edge_index e : edges(mesh))
    to_shape_from(CGAL::midpoint(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
  for(Mesh::Face_index f : faces(mesh))
  {
    const Mesh::Halfedge_index h = halfedge(f, mesh);
    to_shape_from(CGAL::centroid(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                                 mesh.point(target(next(h, mesh), mesh))));
  }
  for(const K::Point_3& p : nodes)
  {
    const double d = std::sqrt(mesh_tree.squared_distance(p));
    if(d > to_mesh)
    {
      to_mesh = d;
      farthest_from_mesh = p;
    }
  }
  return true;
}

int usage()
{
  std::cerr << "Usage: cad_check FILE.step|.stp|.iges|.igs [--distance-to MESH]\n"
               "Reads the file with OpenCASCADE and prints faces, shells, shared and free edges,\n"
               "validity and bounding box; with --distance-to, the largest distances between the\n"
               "shape and MESH (OFF, OBJ, PLY, STL) in both directions, absolute and relative to the\n"
               "mesh's bounding-box diagonal, and where they are. Exit codes: 0 valid, 1 bad usage,\n"
               "2 unreadable, 3 not valid.\n";
  return 1;
}

} // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  if(!(args.size() == 1 || (args.size() == 3 && args[1] == "--distance-to")) || args[0] == "--help" || args[0] == "-h")
    return usage();
  const std::string path = args[0];
  Mesh mesh;
  if(args.size() == 3)
  {
    const CGAL::T_spline_fitting::Mesh_check_result r = CGAL::T_spline_fitting::read_and_check_mesh(args[2], mesh);
    if(!r.is_valid())
    {
      std::cerr << "cad_check: " << r.problem.message() << "\n";
      return 2;
    }
  }
  TopoDS_Shape shape;
  int roots = 0;
  if(!read_shape(path, shape, roots))
  {
    std::cerr << "cad_check: cannot read a shape from '" << path << "' (give a STEP or IGES file)\n";
    return 2;
  }

  TopTools_IndexedMapOfShape faces, shells, solids, vertices;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  int closed_shells = 0;
  for(int i = 1; i <= shells.Extent(); ++i)
    closed_shells += BRep_Tool::IsClosed(shells(i)) ? 1 : 0;

  TopTools_IndexedDataMapOfShapeListOfShape faces_of_edge;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of_edge);
  int free_edges = 0, shared_edges = 0, other_edges = 0;
  for(int i = 1; i <= faces_of_edge.Extent(); ++i)
  {
    if(BRep_Tool::Degenerated(TopoDS::Edge(faces_of_edge.FindKey(i))))
      continue;
    // A seam lists its face twice; count distinct faces.
    TopTools_IndexedMapOfShape distinct;
    for(const TopoDS_Shape& f : faces_of_edge(i))
      distinct.Add(f);
    const int n = distinct.Extent();
    (n == 1 ? free_edges : n == 2 ? shared_edges : other_edges) += 1;
  }

  const bool valid = BRepCheck_Analyzer(shape).IsValid();
  Bnd_Box box;
  BRepBndLib::Add(shape, box);

  std::cout << "file          " << path << "\n"
            << "roots         " << roots << "\n"
            << "faces         " << faces.Extent() << "\n"
            << "shells        " << shells.Extent() << " (" << closed_shells << " closed)\n"
            << "solids        " << solids.Extent() << "\n"
            << "edges         " << faces_of_edge.Extent() << " (" << shared_edges << " shared by 2 faces, " << free_edges
            << " free, " << other_edges << " with more faces)\n"
            << "vertices      " << vertices.Extent() << "\n"
            << "valid         " << (valid ? "yes" : "no") << "\n";
  if(!box.IsVoid())
  {
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    std::cout << "bounding box  (" << x0 << ", " << y0 << ", " << z0 << ") - (" << x1 << ", " << y1 << ", " << z1 << ")\n";
  }
  if(args.size() == 3)
  {
    const CGAL::Bbox_3 b = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
    const double diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                                      CGAL::square(b.zmax() - b.zmin()));
    double to_shape = 0, to_mesh = 0;
    K::Point_3 at_mesh = CGAL::ORIGIN, at_shape = CGAL::ORIGIN;
    std::size_t triangles = 0;
    // A chord error far below any tolerance worth asking for (1e-5 of the diagonal).
    if(!two_sided_distance(shape, mesh, 1e-5 * diagonal, to_shape, at_mesh, to_mesh, at_shape, triangles))
    {
      std::cerr << "cad_check: OpenCASCADE could not tessellate every face\n";
      return 3;
    }
    std::cout << "tessellation  " << triangles << " triangles (chord deflection " << 1e-5 * diagonal << ")\n"
              << "mesh->shape   " << to_shape << " (relative " << to_shape / diagonal << ") at the mesh point ("
              << at_mesh << ")\n"
              << "shape->mesh   " << to_mesh << " (relative " << to_mesh / diagonal << ") at the shape point ("
              << at_shape << ")\n";
  }
  return valid ? 0 : 3;
}
