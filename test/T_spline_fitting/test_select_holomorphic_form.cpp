// The choice of the holomorphic form and what is measured on it: the modulus of a torus of
// revolution (basis-free, converging like h^2), the class enumeration, the zeros (sum rule,
// Banchoff, face-field index), the flat chart, the cylinder decomposition, the expected moduli of
// the development meshes (notes/conformal_findings.md), jitter invariance and the refusal of a
// collapsing conformal factor.
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/select_holomorphic_form.h>

#include "analytic_meshes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
using tsf_test::Mesh;

namespace {

TSF::Holomorphic_form_selection select_on(const Mesh& m, TSF::Holomorphic_basis<Mesh>* basis_out = nullptr)
{
  TSF::Holomorphic_basis<Mesh> b = TSF::compute_holomorphic_basis(m);
  EXPECT_TRUE(b.status.is_ok()) << b.status.message;
  TSF::Holomorphic_form_selection s = TSF::select_holomorphic_form(b);
  if(basis_out != nullptr)
    *basis_out = std::move(b);
  return s;
}

// The flat chart agrees with omega on every face, and its two sides agree up to the stored
// translation across every cut edge (and exactly across the other edges).
void expect_consistent_chart(const TSF::Holomorphic_basis<Mesh>& b, const TSF::Holomorphic_form& h)
{
  const auto& m = b.mesh;
  const TSF::Flat_chart& c = h.chart;
  double scale = 0;
  for(const auto& w : h.omega) scale = std::max(scale, std::abs(w));
  for(std::size_t f = 0; f < m.nf; ++f)
    for(int i = 0; i < 3; ++i)
      EXPECT_LT(std::abs(c.z[f][(i + 1) % 3] - c.z[f][i] - m.along_face(h.omega, f, i)), 1e-9 * (1 + scale));
  std::map<std::size_t, std::complex<double> > translation;
  for(std::size_t k = 0; k < c.cut_edges.size(); ++k)
    translation[c.cut_edges[k]] = c.cut_translations[k];
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const std::size_t fl = m.edge_face[e][0], fr = m.edge_face[e][1];
    const int il = m.edge_local[e][0], ir = m.edge_local[e][1];
    const std::complex<double> t = translation.count(e) ? translation[e] : std::complex<double>(0, 0);
    // source of e: corner il of fl, corner ir+1 of fr; target: corner il+1 of fl, corner ir of fr
    EXPECT_LT(std::abs(c.z[fr][(ir + 1) % 3] - c.z[fl][il] - t), 1e-8);
    EXPECT_LT(std::abs(c.z[fr][ir] - c.z[fl][(il + 1) % 3] - t), 1e-8);
    // the vertical part of a translation is an exact integer
    EXPECT_EQ(t.imag(), std::round(t.imag()));
  }
}

void expect_consistent_cylinders(const TSF::Holomorphic_basis<Mesh>& b, const TSF::Holomorphic_form& h)
{
  ASSERT_TRUE(h.cylinders.ok) << h.cylinders.problem;
  double flat_area = 0;
  for(std::size_t f = 0; f < b.mesh.nf; ++f) flat_area += h.chart.area(f);
  double sum = 0;
  for(const auto& c : h.cylinders.cylinders)
  {
    EXPECT_GT(c.height, 0);
    EXPECT_LE(c.height, 1 + 1e-12);
    EXPECT_GT(c.circumference, 0);
    sum += c.area;
  }
  EXPECT_NEAR(sum, flat_area, 1e-10 * flat_area);
  EXPECT_NEAR(flat_area, h.energy, 1e-8 * h.energy); // the flat area is the Dirichlet energy of Im omega
  // a zero of order m sends 2(m+1) horizontal prongs, i.e. m+1 critical leaves that start and end at it
  std::map<std::size_t, int> leaves;
  for(const auto& leaf : h.cylinders.leaves)
  {
    ++leaves[leaf.saddle];
    for(std::size_t f : {leaf.faces.front(), leaf.faces.back()})
    {
      const auto& v = b.mesh.face_vertex[f];
      EXPECT_TRUE(v[0] == leaf.saddle || v[1] == leaf.saddle || v[2] == leaf.saddle);
    }
  }
  for(std::size_t i = 0; i < h.zeros.vertices.size(); ++i)
    EXPECT_EQ(leaves[h.zeros.vertices[i]], h.zeros.multiplicities[i] + 1);
}

} // namespace

TEST(SelectHolomorphicForm, TorusModulusConvergesToISqrt3)
{
  const double expected = std::sqrt(3.0);
  double previous = 1e300;
  for(int n : {12, 24, 48})
  {
    TSF::Holomorphic_basis<Mesh> b;
    const auto s = select_on(tsf_test::make_torus(2, 1, 2 * n, n), &b);
    ASSERT_TRUE(s.status.is_ok()) << s.status.message;
    const double error = std::abs(s.lattice.tau - std::complex<double>(0, expected));
    EXPECT_LT(error, 0.3 * previous) << "O(h^2): the error must drop by about 4 per refinement";
    previous = error;
    if(n == 48)
    {
      EXPECT_LT(error, 0.01 * expected) << "tau = " << s.lattice.tau;
      EXPECT_LT(error, 1e-3); // measured: 1.732548 (96x48)
    }
    // shortest period horizontal, no twist, one cylinder of modulus Im tau, no zero, no fold
    EXPECT_NEAR(s.lattice.w1.imag(), 0.0, 1e-12);
    EXPECT_NEAR(s.lattice.twist, 0.0, 1e-6 * s.lattice.circumference);
    ASSERT_EQ(s.form.cylinders.cylinders.size(), 1u);
    EXPECT_NEAR(s.form.smallest_modulus(), s.lattice.tau.imag(), 1e-8);
    EXPECT_TRUE(s.form.zeros.vertices.empty());
    EXPECT_TRUE(s.form.zeros.is_consistent()) << s.form.zeros.disagreements();
    EXPECT_EQ(s.form.chart.flipped_faces, 0u);
    expect_consistent_chart(b, s.form);
    expect_consistent_cylinders(b, s.form);
    // the conformal factor of a torus of revolution spans ln(((R+r)/(R-r))^2) = ln 9
    EXPECT_NEAR(s.form.log_area_ratio_spread, std::log(9.0), 0.1);
  }
}

TEST(SelectHolomorphicForm, EnumerationAgreesWithTheBox)
{
  CGAL::Random rnd(7);
  for(int n : {4, 6, 8})
  {
    Eigen::MatrixXd a(n, n);
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) a(i, j) = rnd.get_double(-1, 1);
    const Eigen::MatrixXd G = a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
    std::vector<TSF::internal::Integral_class> box = TSF::internal::classes_in_box(G);
    std::vector<TSF::internal::Integral_class> fp = TSF::internal::classes_by_enumeration(G, 2.0);
    auto by_energy = [](const TSF::internal::Integral_class& x, const TSF::internal::Integral_class& y) { return x.energy < y.energy; };
    std::sort(box.begin(), box.end(), by_energy);
    std::sort(fp.begin(), fp.end(), by_energy);
    ASSERT_FALSE(fp.empty());
    EXPECT_NEAR(fp.front().energy, box.front().energy, 1e-12);
    // every box class within twice the minimum is found by the enumeration
    std::size_t within = 0;
    for(const auto& c : box)
      if(c.energy <= 2 * box.front().energy * (1 - 1e-12))
      {
        ++within;
        EXPECT_TRUE(std::any_of(fp.begin(), fp.end(), [&](const TSF::internal::Integral_class& d) { return d.k == c.k; }));
      }
    EXPECT_GE(fp.size(), within);
    const auto chosen = TSF::internal::lowest_energy_classes(G, 24, 2.0);
    EXPECT_LE(chosen.size(), 24u);
    for(std::size_t i = 1; i < chosen.size(); ++i) EXPECT_LE(chosen[i - 1].energy, chosen[i].energy);
  }
}

// Genus 133 (cheese.off of CGAL's data): 133 handles whose forms barely interact, seen through a
// random unimodular change of basis. The lowest classes are known: each handle h contributes
// three of energy s_h (s_h = 1 + h / 1000), and no class mixing handles is within twice the
// minimum. The reduction and the enumeration must find them in 266 dimensions.
TEST(SelectHolomorphicForm, EnumerationInHighGenusFindsTheKnownLowestClasses)
{
  const int handles = 133, n = 2 * handles;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, n);
  for(int h = 0; h < handles; ++h)
  {
    const double s = 1 + h / 1000.0;
    G(2 * h, 2 * h) = G(2 * h + 1, 2 * h + 1) = s;
    G(2 * h, 2 * h + 1) = G(2 * h + 1, 2 * h) = 0.5 * s;
  }
  CGAL::Random rnd(11);
  Eigen::MatrixXd W = Eigen::MatrixXd::Identity(n, n);
  for(int step = 0; step < 4 * n; ++step)
  {
    const int i = rnd.get_int(0, n), j = rnd.get_int(0, n);
    if(i != j)
      W.col(i) += double(rnd.get_int(-2, 3)) * W.col(j);
  }
  const Eigen::MatrixXd Gw = W.transpose() * G * W;

  const Eigen::MatrixXd U = TSF::internal::lll_reduce(Gw);
  const Eigen::MatrixXd Q = U.transpose() * Gw * U;
  EXPECT_NEAR(std::abs((W * U).fullPivLu().determinant()), 1.0, 1e-6) << "the reduction is unimodular";
  EXPECT_LT(Q.diagonal().maxCoeff(), 2.0) << "the reduced basis is made of short vectors";

  const auto chosen = TSF::internal::lowest_energy_classes(Gw, 24, 2.0);
  ASSERT_EQ(chosen.size(), 24u);
  for(std::size_t c = 0; c < chosen.size(); ++c)
  {
    EXPECT_NEAR(chosen[c].energy, 1 + double(c / 3) / 1000.0, 1e-9) << "class " << c;
    // the class in the handles' own basis is one of the three short vectors of one handle
    Eigen::VectorXd k(n);
    for(int i = 0; i < n; ++i) k(i) = double(chosen[c].k[i]);
    const Eigen::VectorXd on_handles = W * k;
    int handles_used = 0;
    for(int h = 0; h < handles; ++h)
      handles_used += on_handles(2 * h) != 0 || on_handles(2 * h + 1) != 0 ? 1 : 0;
    EXPECT_EQ(handles_used, 1) << "class " << c;
    EXPECT_LE(on_handles.lpNorm<1>(), 2.0) << "class " << c;
  }
}

TEST(SelectHolomorphicForm, LatticeReductionOfKnownLattices)
{
  // tau = i sqrt 3 given through a skewed basis (1, 2 + i sqrt 3)
  const auto r = TSF::internal::reduce_lattice(std::complex<double>(1, 0), std::complex<double>(2, std::sqrt(3.0)));
  EXPECT_NEAR(std::abs(r.tau() - std::complex<double>(0, std::sqrt(3.0))), 0, 1e-12);
  const long det = r.basis[0][0] * r.basis[1][1] - r.basis[0][1] * r.basis[1][0];
  EXPECT_EQ(std::labs(det), 1);
  // hexagonal lattice: |tau| = 1, Re tau = +-1/2
  const auto h = TSF::internal::reduce_lattice(std::complex<double>(3, 0), std::complex<double>(1.5 + 6, 1.5 * std::sqrt(3.0)));
  EXPECT_NEAR(std::abs(h.tau()), 1, 1e-12);
  EXPECT_NEAR(std::abs(h.tau().real()), 0.5, 1e-12);
}

// ---- the development meshes -------------------------------------------------------------------

struct Expected_form
{
  const char* file;
  std::size_t genus;
  double modulus;   ///< smallest-cylinder modulus (genus >= 2) or reduced |tau| (genus 1); 0: not measured
};

class SelectHolomorphicFormOnMeshes : public ::testing::TestWithParam<Expected_form> {};

TEST_P(SelectHolomorphicFormOnMeshes, ZerosChartsCylindersAndModuli)
{
  const Expected_form& x = GetParam();
  const std::string path = tsf_test::find_mesh(x.file);
  if(path.empty())
    GTEST_SKIP() << x.file << " not found (shared development meshes absent)";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  TSF::Holomorphic_basis<Mesh> b;
  const auto s = select_on(m, &b);
  ASSERT_TRUE(s.status.is_ok()) << s.status.message;
  const TSF::Holomorphic_form& h = s.form;
  EXPECT_TRUE(h.is_admissible()) << h.rejection;
  // zeros: sum rule, no extremum, Banchoff, cross-checked by the index of the face field
  EXPECT_EQ(h.zeros.multiplicity_sum, 2 * long(x.genus) - 2);
  EXPECT_TRUE(h.zeros.extrema.empty());
  EXPECT_TRUE(h.zeros.satisfies_banchoff());
  EXPECT_TRUE(h.zeros.index_disagreements.empty()) << h.zeros.disagreements();
  // folds only in the faces touching a zero
  EXPECT_EQ(h.flipped_outside_zero_stars, 0u);
  expect_consistent_chart(b, h);
  expect_consistent_cylinders(b, h);
  // the energy-minimal class has 3g - 3 cylinders (1 for a torus) when its zeros are simple
  const auto& lowest = s.candidates.front();
  if(lowest.zeros == 2 * x.genus - 2 && lowest.extrema == 0)
  {
    EXPECT_EQ(lowest.cylinders, x.genus == 1 ? 1u : 3 * x.genus - 3);
  }
  if(x.modulus > 0)
  {
    const double measured = x.genus == 1 ? std::abs(s.lattice.tau) : h.smallest_modulus();
    EXPECT_NEAR(measured, x.modulus, 0.02 * x.modulus) << x.file;
  }
  EXPECT_LT(s.enumeration_seconds + s.evaluation_seconds + s.zeros_seconds, 5.0);
}

// Moduli from notes/conformal_findings.md: eight 0.27, fertility 0.26 (fattest class); genus 1:
// our basis-free |tau| (periods of the energy-minimal integral form), see the test below for knot.
INSTANTIATE_TEST_SUITE_P(Meshes, SelectHolomorphicFormOnMeshes,
                         ::testing::Values(Expected_form{"eight.off", 2, 0.27}, Expected_form{"3holes.off", 3, 0},
                                           Expected_form{"fertility.off", 4, 0.26}, Expected_form{"kitten.off", 1, 2.183},
                                           Expected_form{"rocker_arm.obj", 1, 1.288}, Expected_form{"botijo.off", 5, 0},
                                           Expected_form{"casting.off", 9, 0}, Expected_form{"knot.stl", 1, 12.26}),
                         [](const ::testing::TestParamInfo<Expected_form>& info) {
                           std::string n = info.param.file;
                           for(char& c : n) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(SelectHolomorphicForm, KnotReferenceModulusIsTheOtherOneFormEstimate)
{
  // The reference measured |tau| = 13.03 on knot.stl from the periods of omega_i = h_i + i *h_i for
  // one basis element. On this coarse mesh (800 vertices, |C^2 + I| = 0.06) the two basis elements
  // give 13.03 and 12.26; the selected form (energy-minimal integral class, independent of the
  // basis) gives 12.26.
  const std::string path = tsf_test::find_mesh("knot.stl");
  if(path.empty())
    GTEST_SKIP() << "knot.stl not found";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  TSF::Holomorphic_basis<Mesh> b;
  const auto s = select_on(m, &b);
  ASSERT_TRUE(s.status.is_ok());
  double largest = 0;
  for(int i = 0; i < 2; ++i)
  {
    const auto r = TSF::internal::reduce_lattice(b.period_matrix(0, i), b.period_matrix(1, i));
    largest = std::max(largest, std::abs(r.tau()));
  }
  EXPECT_NEAR(largest, 13.03, 0.02 * 13.03);
  EXPECT_NEAR(std::abs(s.lattice.tau), 12.26, 0.01 * 12.26);
}

class JitteredMeshes : public ::testing::TestWithParam<const char*> {};

TEST_P(JitteredMeshes, SameZeroCount)
{
  const std::string path = tsf_test::find_mesh(GetParam());
  if(path.empty())
    GTEST_SKIP() << GetParam() << " not found (shared development meshes absent)";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto s = select_on(m);
  tsf_test::jitter(m, 0.01, 17);
  const auto t = select_on(m);
  ASSERT_TRUE(s.status.is_ok() && t.status.is_ok()) << s.status.message << " / " << t.status.message;
  EXPECT_EQ(s.form.zeros.vertices.size(), t.form.zeros.vertices.size());
  EXPECT_EQ(s.candidates.front().zeros, t.candidates.front().zeros);
  EXPECT_EQ(t.form.zeros.multiplicity_sum, s.form.zeros.multiplicity_sum);
  EXPECT_TRUE(t.form.zeros.extrema.empty());
}

INSTANTIATE_TEST_SUITE_P(Meshes, JitteredMeshes,
                         ::testing::Values("eight.off", "3holes.off", "fertility.off", "kitten.off", "rocker_arm.obj",
                                           "botijo.off", "casting.off"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for(char& c : n) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// ---- CGAL's datasets (Debian libcgal-demo) --------------------------------------------------------

namespace {

// Extracts meshes/<name> from CGAL's data archive into a scratch folder; "" if unavailable.
std::string cgal_dataset_mesh(const std::string& name)
{
  const std::string archive = TSF_CGAL_DATA_ARCHIVE;
  if(!tsf_test::file_exists(archive))
    return std::string();
  const std::string out = tsf_test::scratch_dir() + "/" + name;
  const std::string cmd = "tar -xzOf '" + archive + "' 'data/meshes/" + name + "' > '" + out + "' 2>/dev/null";
  return std::system(cmd.c_str()) == 0 ? out : std::string();
}

} // namespace

TEST(SelectHolomorphicForm, RefusesTheCollapsingFemur)
{
  // two small handles at the end of a long bone: the form decays to round-off along the shaft
  const std::string path = cgal_dataset_mesh("femur.off");
  if(path.empty())
    GTEST_SKIP() << "CGAL's data archive is not installed";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto s = select_on(m);
  EXPECT_EQ(s.status.code, TSF::Conformal_status::COLLAPSED);
  EXPECT_NE(s.status.message.find("conformal factor"), std::string::npos);
  EXPECT_GT(s.form.log_area_ratio_spread, TSF::maximum_log_area_ratio_spread);
}

TEST(SelectHolomorphicForm, DoubleTorusExampleFattestClass)
{
  const std::string path = cgal_dataset_mesh("double-torus-example.off");
  if(path.empty())
    GTEST_SKIP() << "CGAL's data archive is not installed";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto s = select_on(m);
  ASSERT_TRUE(s.status.is_ok()) << s.status.message;
  // conformal_findings.md: 0.053 for the energy-minimal class, 0.29 for the fattest one
  EXPECT_NEAR(s.candidates.front().smallest_modulus, 0.053, 0.02 * 0.053);
  EXPECT_NEAR(s.form.smallest_modulus(), 0.29, 0.02 * 0.29);
}

class IntrinsicDelaunayMeshes : public ::testing::TestWithParam<const char*> {};

TEST_P(IntrinsicDelaunayMeshes, ChoosesAnEquallyFatForm)
{
  // design_notes_conformal.md: on the intrinsic Delaunay triangulation (zeros and leaves traced on
  // it too) the chosen form has the same zeros and the same smallest modulus
  const std::string path = tsf_test::find_mesh(GetParam());
  if(path.empty())
    GTEST_SKIP() << GetParam() << " not found (shared development meshes absent)";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  const auto s = select_on(m);
  const auto bi = TSF::compute_holomorphic_basis(m, TSF::parameters::intrinsic_delaunay(true));
  ASSERT_TRUE(bi.status.is_ok()) << bi.status.message;
  const auto si = TSF::select_holomorphic_form(bi);
  ASSERT_TRUE(s.status.is_ok() && si.status.is_ok()) << si.status.message;
  EXPECT_TRUE(si.form.zeros.is_consistent()) << si.form.zeros.disagreements();
  EXPECT_EQ(si.form.zeros.vertices.size(), s.form.zeros.vertices.size());
  EXPECT_NEAR(si.form.smallest_modulus(), s.form.smallest_modulus(), 0.01 * s.form.smallest_modulus());
  expect_consistent_chart(bi, si.form);
  expect_consistent_cylinders(bi, si.form);
}

INSTANTIATE_TEST_SUITE_P(Meshes, IntrinsicDelaunayMeshes,
                         ::testing::Values("eight.off", "3holes.off", "fertility.off", "kitten.off", "casting.off"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for(char& c : n) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
