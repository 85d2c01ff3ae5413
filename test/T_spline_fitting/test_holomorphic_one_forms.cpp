// The holomorphic basis: exact certificates (2g leftover edges, closed integer cocycles, integer
// unimodular wedge matrix, co-closedness, periods) on analytic tori and on the development meshes,
// the conformal factor of a torus of revolution, the property maps, solvers and refusals.
#include <CGAL/T_spline_fitting/holomorphic_one_forms.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include "analytic_meshes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
using tsf_test::Mesh;

namespace {

void expect_certificates(const TSF::Holomorphic_basis<Mesh>& b, std::size_t genus)
{
  ASSERT_TRUE(b.status.is_ok()) << b.status.message;
  EXPECT_EQ(b.genus, genus);
  EXPECT_EQ(b.leftover_edges, 2 * genus);
  EXPECT_EQ(b.cocycle_face_defect, 0);
  EXPECT_LT(b.max_wedge_rounding_error, 1e-9);
  EXPECT_EQ(std::abs(b.wedge_determinant), 1);
  EXPECT_LE(b.max_coclosedness_residual, 1e-10);
  // the wedge matrix of the integer cocycles is the same integer matrix
  const Eigen::MatrixXd w_theta = TSF::internal::wedge_matrix(b.mesh, b.cocycles);
  EXPECT_LT((w_theta - b.wedge).cwiseAbs().maxCoeff(), 1e-9);
  // the harmonic forms are closed to round-off (integers plus vertex differences)
  for(const auto& h : b.harmonic)
    EXPECT_LT(TSF::internal::max_face_defect(b.mesh, h), 1e-9);
  // periods of h_i along loop j are delta_ij, so the period matrix is I + iC
  for(std::size_t j = 0; j < 2 * genus; ++j)
    for(std::size_t i = 0; i < 2 * genus; ++i)
    {
      EXPECT_NEAR(b.period_matrix(j, i).real(), i == j ? 1.0 : 0.0, 1e-9);
      EXPECT_NEAR(b.period_matrix(j, i).imag(), b.conjugate(j, i), 1e-9);
    }
}

double correlation(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = double(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

} // namespace

TEST(HolomorphicOneForms, TorusCertificatesAndConvergingConjugate)
{
  double previous = 1e300;
  for(int n : {12, 24, 48})
  {
    const auto b = TSF::compute_holomorphic_basis(tsf_test::make_torus(2, 1, 2 * n, n));
    expect_certificates(b, 1);
    // C^2 = -I and C = C' hold only in the limit: their defects decrease like h^2
    EXPECT_LT(b.conjugate_square_defect, 0.25 * previous * 1.1);
    EXPECT_LT(b.conjugate_discrepancy, 2 * b.conjugate_square_defect + 1e-12);
    previous = b.conjugate_square_defect;
  }
}

TEST(HolomorphicOneForms, TorusConformalFactorFollowsTheDistanceToTheAxis)
{
  const Mesh torus = tsf_test::make_torus(2, 1, 96, 48);
  const auto b = TSF::compute_holomorphic_basis(torus);
  ASSERT_TRUE(b.status.is_ok()) << b.status.message;
  const TSF::internal::Indexed_triangle_mesh& m = b.mesh;
  std::vector<double> factor, distance;
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    // z(corner 1) - z(corner 0) along edge 0, z(corner 2) - z(corner 0) against edge 2
    const std::complex<double> z1 = double(m.face_sign[f][0]) * b.holomorphic(0, m.face_edge[f][0]);
    const std::complex<double> z2 = -double(m.face_sign[f][2]) * b.holomorphic(0, m.face_edge[f][2]);
    const double flat_area = 0.5 * std::abs((std::conj(z1) * z2).imag());
    const auto l = TSF::internal::face_lengths(m, f);
    factor.push_back(std::sqrt(TSF::internal::triangle_area_from_lengths(l[0], l[1], l[2]) / flat_area));
    double rho = 0; // R + r cos v at the centroid
    for(int c = 0; c < 3; ++c)
    {
      const auto& p = torus.point(b.indexing.vertices[m.face_vertex[f][c]]);
      rho += std::sqrt(p.x() * p.x() + p.y() * p.y()) / 3;
    }
    distance.push_back(rho);
  }
  EXPECT_GT(correlation(factor, distance), 0.999);
}

TEST(HolomorphicOneForms, PropertyMapsOnTheSurfaceMesh)
{
  Mesh torus = tsf_test::make_torus(2, 1, 24, 12);
  const auto b = TSF::compute_holomorphic_basis(torus);
  ASSERT_TRUE(b.status.is_ok());
  TSF::store_holomorphic_basis(torus, b);
  for(std::size_t i = 0; i < 2; ++i)
  {
    auto found = torus.property_map<Mesh::Edge_index, std::complex<double> >("e:omega_" + std::to_string(i));
    ASSERT_TRUE(found.second);
    // closed on every face: the sum of omega over the ccw halfedges vanishes
    double worst = 0;
    for(auto f : torus.faces())
    {
      std::complex<double> s(0, 0);
      for(auto h : CGAL::halfedges_around_face(torus.halfedge(f), torus))
        s += (torus.halfedge(torus.edge(h), 0) == h ? 1.0 : -1.0) * found.first[torus.edge(h)];
      worst = std::max(worst, std::abs(s));
    }
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(HolomorphicOneForms, ExplicitSolverGivesTheSameBasis)
{
  const Mesh torus = tsf_test::make_torus(2, 1, 32, 16);
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > LDLT;
  const auto a = TSF::compute_holomorphic_basis(torus);
  const auto b = TSF::compute_holomorphic_basis(torus, TSF::parameters::sparse_linear_solver(LDLT()).verbose(false));
  ASSERT_TRUE(a.status.is_ok() && b.status.is_ok());
  EXPECT_LT((a.conjugate - b.conjugate).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LE(b.max_coclosedness_residual, 1e-10);
}

TEST(HolomorphicOneForms, AnyFaceGraphAndKernel)
{
  // the same torus as a Polyhedron_3 over Simple_cartesian<double>, with an explicit point map
  typedef CGAL::Simple_cartesian<double> SC;
  typedef CGAL::Polyhedron_3<SC> Polyhedron;
  const Mesh torus = tsf_test::make_torus(2, 1, 24, 12);
  Polyhedron p;
  CGAL::copy_face_graph(torus, p);
  const auto a = TSF::compute_holomorphic_basis(torus);
  const auto b = TSF::compute_holomorphic_basis(p, TSF::parameters::vertex_point_map(get(CGAL::vertex_point, p)).geom_traits(SC()));
  ASSERT_TRUE(b.status.is_ok()) << b.status.message;
  EXPECT_EQ(b.leftover_edges, 2u);
  EXPECT_EQ(std::abs(b.wedge_determinant), 1);
  // the invariants of the basis agree (the bases may differ by an integral change)
  EXPECT_NEAR(a.inner_product.determinant(), b.inner_product.determinant(), 1e-9);
  EXPECT_NEAR((a.conjugate * a.conjugate).trace(), (b.conjugate * b.conjugate).trace(), 1e-9);
}

TEST(HolomorphicOneForms, RefusesSurfacesWithoutHolomorphicForms)
{
  const auto disk = TSF::compute_holomorphic_basis(tsf_test::make_rectangle(1, 1, 4, 4));
  EXPECT_EQ(disk.status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  EXPECT_NE(disk.status.message.find("boundary"), std::string::npos);
  Mesh sphere;
  CGAL::make_icosahedron(sphere, tsf_test::Point_3(0, 0, 0), 1.0);
  const auto s = TSF::compute_holomorphic_basis(sphere);
  EXPECT_EQ(s.status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  Mesh two = tsf_test::make_torus(2, 1, 12, 6), other = tsf_test::make_torus(2, 1, 12, 6);
  for(auto v : other.vertices()) other.point(v) = other.point(v) + tsf_test::Kernel::Vector_3(10, 0, 0);
  two.join(other);
  const auto t = TSF::compute_holomorphic_basis(two);
  EXPECT_EQ(t.status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  Mesh quad; // a quadrilateral face
  auto v0 = quad.add_vertex(tsf_test::Point_3(0, 0, 0)), v1 = quad.add_vertex(tsf_test::Point_3(1, 0, 0)),
       v2 = quad.add_vertex(tsf_test::Point_3(1, 1, 0)), v3 = quad.add_vertex(tsf_test::Point_3(0, 1, 0));
  quad.add_face(v0, v1, v2, v3);
  EXPECT_EQ(TSF::compute_holomorphic_basis(quad).status.code, TSF::Conformal_status::NOT_A_TRIANGLE_MESH);
}

// ---- the development meshes -------------------------------------------------------------------

struct Real_mesh
{
  const char* file;
  std::size_t genus;
};

class HolomorphicOneFormsOnMeshes : public ::testing::TestWithParam<Real_mesh> {};

TEST_P(HolomorphicOneFormsOnMeshes, ExactCertificates)
{
  const std::string path = tsf_test::find_mesh(GetParam().file);
  if(path.empty())
    GTEST_SKIP() << GetParam().file << " not found (shared development meshes absent)";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto b = TSF::compute_holomorphic_basis(m);
  expect_certificates(b, GetParam().genus);
  EXPECT_LT(b.factorization_seconds, 2.0);
  RecordProperty("negative_cotangent_weights", int(b.negative_cotangent_weights));
}

INSTANTIATE_TEST_SUITE_P(Meshes, HolomorphicOneFormsOnMeshes,
                         ::testing::Values(Real_mesh{"eight.off", 2}, Real_mesh{"3holes.off", 3},
                                           Real_mesh{"fertility.off", 4}, Real_mesh{"kitten.off", 1},
                                           Real_mesh{"rocker_arm.obj", 1}, Real_mesh{"botijo.off", 5},
                                           Real_mesh{"casting.off", 9}, Real_mesh{"knot.stl", 1}),
                         [](const ::testing::TestParamInfo<Real_mesh>& info) {
                           std::string n = info.param.file;
                           for(char& c : n) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST_P(HolomorphicOneFormsOnMeshes, IntrinsicDelaunayBasis)
{
  const std::string path = tsf_test::find_mesh(GetParam().file);
  if(path.empty())
    GTEST_SKIP() << GetParam().file << " not found (shared development meshes absent)";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto b = TSF::compute_holomorphic_basis(m, TSF::parameters::intrinsic_delaunay(true));
  expect_certificates(b, GetParam().genus);
  EXPECT_TRUE(b.intrinsic);
  EXPECT_EQ(b.negative_cotangent_weights, 0u) << "of " << b.input_negative_cotangent_weights << " on the input";
  // the forms carried back to the input edges are closed on the input faces
  const auto& input = TSF::compute_holomorphic_basis(m).mesh;
  for(std::size_t i = 0; i < 2 * GetParam().genus; ++i)
    EXPECT_LT(TSF::internal::max_face_defect(input, b.holomorphic_on_input(i)), 1e-9);
}

TEST(HolomorphicOneForms, IntrinsicFlipsCarryCochainsExactly)
{
  // a torus with random diagonals and strong jitter has many obtuse triangles
  Mesh torus = tsf_test::make_torus(2, 1, 40, 20);
  tsf_test::jitter(torus, 0.3, 5);
  const auto b = TSF::compute_holomorphic_basis(torus);
  ASSERT_TRUE(b.status.is_ok());
  ASSERT_GT(b.negative_cotangent_weights, 0u);
  TSF::internal::Indexed_triangle_mesh idt = b.mesh;
  std::vector<TSF::internal::Integer_cochain> carried = b.cocycles;
  const auto report = TSF::internal::make_intrinsic_delaunay(idt, carried);
  EXPECT_GT(report.flips, 0u);
  EXPECT_EQ(report.negative_weights_after, 0u);
  EXPECT_EQ(TSF::internal::compute_cotangent_weights(idt).negative_weights, 0u);
  for(std::size_t i = 0; i < carried.size(); ++i)
  {
    EXPECT_EQ(TSF::internal::max_face_defect(idt, carried[i]), 0.0);
    TSF::internal::Integer_cochain back = carried[i];
    TSF::internal::undo_intrinsic_flips(report.log, back);
    EXPECT_EQ(back, b.cocycles[i]);
  }
  // the same surface: total area unchanged
  double a0 = 0, a1 = 0;
  for(double a : TSF::internal::compute_cotangent_weights(b.mesh).area) a0 += a;
  for(double a : TSF::internal::compute_cotangent_weights(idt).area) a1 += a;
  EXPECT_NEAR(a0, a1, 1e-12 * a0);
}
