// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package. CGAL 5.5 fixes the member functions of
// CGAL::Named_function_parameters inside its class, so a third-party tag cannot be chained after a
// CGAL parameter. We derive a class from CGAL's that has, as members, every CGAL parameter and
// every parameter of this package; all of them return our class again, so chains mix freely:
//
//   namespace TSF = CGAL::T_spline_fitting;
//   TSF::parameters::position_tolerance(0.001).vertex_point_map(vpm).normal_tolerance(0.05)
//
// The result is still a CGAL::Named_function_parameters (by inheritance), so
// CGAL::parameters::get_parameter / choose_parameter / is_default_parameter and the
// GetVertexPointMap / GetGeomTraits helpers work on it unchanged. A chain that starts with a CGAL
// parameter (CGAL::parameters::...) is merged with ours by TSF::parameters::combine().

#ifndef CGAL_T_SPLINE_FITTING_NAMED_PARAMETERS_H
#define CGAL_T_SPLINE_FITTING_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace T_spline_fitting {

#ifndef DOXYGEN_RUNNING
namespace internal_np {
#define CGAL_TSF_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/T_spline_fitting/internal/parameters_interface.h>
#undef CGAL_TSF_add_named_parameter
} // namespace internal_np
#endif

/// A CGAL named-parameter chain that also knows the members of this package.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
class Named_function_parameters : public CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_base;

public:
  typedef Named_function_parameters<T, Tag, Base> self;

  Named_function_parameters() : Cgal_base() {}
  explicit Named_function_parameters(const T& v) : Cgal_base(v) {}
  Named_function_parameters(const T& v, const Base& base) : Cgal_base(v, base) {}

#ifndef DOXYGEN_RUNNING
#define CGAL_add_named_parameter(X, Y, Z)                                                      \
  template <typename K>                                                                        \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const                 \
  {                                                                                            \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);                 \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_TSF_add_named_parameter(X, Y, Z)                                                  \
  template <typename K>                                                                        \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const                       \
  {                                                                                            \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);                       \
  }
#include <CGAL/T_spline_fitting/internal/parameters_interface.h>
#undef CGAL_TSF_add_named_parameter
#endif
};

namespace parameters {

// CGAL's readers of a chain, so that code in this package can say parameters::choose_parameter.
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::get_parameter_reference;
using CGAL::parameters::is_default_parameter;

/// The empty chain: every parameter takes its default.
typedef Named_function_parameters<bool, CGAL::internal_np::all_default_t> Default_named_parameters;
inline Default_named_parameters default_values() { return Default_named_parameters(); }

/// Defaults of the contract (position: fraction of the bounding-box diagonal; normal: |n - n'|).
constexpr double default_position_tolerance = 0.002;
constexpr double default_normal_tolerance = 0.1;
/// The cap on control points when none is given.
constexpr std::size_t default_max_control_points = 200000;

// Free functions that start a chain: every CGAL parameter and every parameter of this package.
#ifndef DOXYGEN_RUNNING
#define CGAL_add_named_parameter(X, Y, Z)                                                      \
  template <typename K>                                                                        \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k)                             \
  {                                                                                            \
    return Named_function_parameters<K, CGAL::internal_np::X>(k);                              \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_TSF_add_named_parameter(X, Y, Z)                                                  \
  template <typename K>                                                                        \
  Named_function_parameters<K, internal_np::X> Z(const K& k)                                   \
  {                                                                                            \
    return Named_function_parameters<K, internal_np::X>(k);                                    \
  }
#include <CGAL/T_spline_fitting/internal/parameters_interface.h>
#undef CGAL_TSF_add_named_parameter
#endif

namespace internal {

// Re-nests the links of a chain on top of `base`; the last link of `np` ends up outermost, so
// "the last one appended wins" still holds. The innermost link of every chain has No_property
// as its base; the empty chain is a single all_default link and adds nothing.
template <typename Base, typename T, typename Tag>
auto append_links(const Base& base,
                  const CGAL::internal_np::Named_params_impl<T, Tag, CGAL::internal_np::No_property>& np)
{
  if constexpr(std::is_same<Tag, CGAL::internal_np::all_default_t>::value)
    return base;
  else
    return Named_function_parameters<T, Tag, Base>(np.v, base);
}

template <typename Base, typename T, typename Tag, typename Next>
auto append_links(const Base& base, const CGAL::internal_np::Named_params_impl<T, Tag, Next>& np)
{
  auto inner = append_links(base, static_cast<const Next&>(np));
  return Named_function_parameters<T, Tag, decltype(inner)>(np.v, inner);
}

} // namespace internal

/// Merges any number of chains (of this package or of CGAL) into one chain of this package.
/// For a tag given more than once, the later chain wins.
template <typename NP>
auto combine(const NP& np)
{
  return internal::append_links(default_values(), np);
}

template <typename NP1, typename NP2, typename... NPs>
auto combine(const NP1& np1, const NP2& np2, const NPs&... nps)
{
  return combine(internal::append_links(combine(np1), np2), nps...);
}

} // namespace parameters
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_NAMED_PARAMETERS_H
