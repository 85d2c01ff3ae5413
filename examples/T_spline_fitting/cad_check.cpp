// cad_check: reads a STEP or IGES file with OpenCASCADE and prints what a CAD system gets from
// it: roots, faces, shells (and how many are closed), edges shared by two faces and free edges,
// whether OpenCASCADE's checker finds the shape valid, and the bounding box.
//
// Usage: cad_check FILE.step|.stp|.iges|.igs
// Exit codes: 0 read and valid, 1 bad usage, 2 unreadable or no shape, 3 read but not valid.

#include <BRepBndLib.hxx>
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
#include <iostream>
#include <string>

namespace {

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

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::cerr << "Usage: cad_check FILE.step|.stp|.iges|.igs\n"
                 "Reads the file with OpenCASCADE and prints faces, shells, shared and free edges,\n"
                 "validity and bounding box. Exit codes: 0 valid, 1 bad usage, 2 unreadable, 3 not valid.\n";
    return 1;
  }
  const std::string path = argv[1];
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
  return valid ? 0 : 3;
}
