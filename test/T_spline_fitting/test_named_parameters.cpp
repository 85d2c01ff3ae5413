// The package's named parameters: defaults, chaining in any order with CGAL's parameters,
// "last one wins", combine() with chains that start with a CGAL parameter.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <gtest/gtest.h>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

struct Read_back
{
  double position, normal;
  int iterations;
  bool verbose;
};

// What a function of the package does with a chain.
template <typename NP>
Read_back read(const NP& np)
{
  using TSF::parameters::choose_parameter;
  using TSF::parameters::get_parameter;
  return {choose_parameter(get_parameter(np, TSF::internal_np::position_tolerance), TSF::parameters::default_position_tolerance),
          choose_parameter(get_parameter(np, TSF::internal_np::normal_tolerance), TSF::parameters::default_normal_tolerance),
          choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), -1),
          choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false)};
}

} // namespace

TEST(NamedParameters, DefaultsWhenNothingIsGiven)
{
  const Read_back r = read(TSF::parameters::default_values());
  EXPECT_EQ(r.position, 0.002);
  EXPECT_EQ(r.normal, 0.1);
  EXPECT_EQ(r.iterations, -1);
  EXPECT_TRUE((TSF::parameters::is_default_parameter<TSF::parameters::Default_named_parameters,
                                                    TSF::internal_np::position_tolerance_t>::value));
}

TEST(NamedParameters, PackageParametersChainWithEachOther)
{
  const Read_back r = read(TSF::parameters::position_tolerance(0.001).normal_tolerance(0.05));
  EXPECT_EQ(r.position, 0.001);
  EXPECT_EQ(r.normal, 0.05);
  const Read_back s = read(TSF::parameters::normal_tolerance(0.2));
  EXPECT_EQ(s.position, 0.002) << "an absent parameter keeps its default";
  EXPECT_EQ(s.normal, 0.2);
}

TEST(NamedParameters, CgalParametersChainInBothDirections)
{
  const Read_back r = read(TSF::parameters::position_tolerance(0.003).number_of_iterations(7).normal_tolerance(0.3).verbose(true));
  EXPECT_EQ(r.position, 0.003);
  EXPECT_EQ(r.normal, 0.3);
  EXPECT_EQ(r.iterations, 7);
  EXPECT_TRUE(r.verbose);
  // A chain may also start with a CGAL parameter taken from our namespace.
  const Read_back s = read(TSF::parameters::verbose(true).position_tolerance(0.004));
  EXPECT_EQ(s.position, 0.004);
  EXPECT_TRUE(s.verbose);
}

TEST(NamedParameters, LastOneWins)
{
  EXPECT_EQ(read(TSF::parameters::position_tolerance(0.1).position_tolerance(0.2)).position, 0.2);
}

TEST(NamedParameters, CombineMergesCgalChains)
{
  const auto np = TSF::parameters::combine(CGAL::parameters::number_of_iterations(3).verbose(true),
                                           TSF::parameters::position_tolerance(0.2), TSF::parameters::normal_tolerance(0.3));
  const Read_back r = read(np);
  EXPECT_EQ(r.position, 0.2);
  EXPECT_EQ(r.normal, 0.3);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_TRUE(r.verbose);
  EXPECT_EQ(read(TSF::parameters::combine(TSF::parameters::position_tolerance(0.2), TSF::parameters::position_tolerance(0.5))).position, 0.5);
  EXPECT_EQ(read(TSF::parameters::combine(CGAL::parameters::default_values())).position, 0.002);
}

TEST(NamedParameters, CgalHelpersSeeThroughOurChains)
{
  Mesh m;
  const auto np = TSF::parameters::position_tolerance(0.5).geom_traits(K()).vertex_point_map(m.points());
  typedef CGAL::GetVertexPointMap<Mesh, decltype(np)>::const_type VPM;
  typedef CGAL::GetGeomTraits<Mesh, decltype(np)>::type GT;
  EXPECT_TRUE((std::is_same<GT, K>::value));
  EXPECT_TRUE((std::is_same<VPM, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> >::value));
  EXPECT_FALSE((TSF::parameters::is_default_parameter<decltype(np), CGAL::internal_np::vertex_point_t>::value));
}
