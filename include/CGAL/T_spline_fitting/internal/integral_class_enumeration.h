// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The lowest-energy primitive integral cohomology classes k (energy k^T G k, G the Gram matrix of
// the harmonic basis): the box |k_j| <= 2 for 2g <= 8 (it holds the shortest classes there), and
// beyond, Fincke-Pohst enumeration on an LLL-reduced Gram matrix.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_INTEGRAL_CLASS_ENUMERATION_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_INTEGRAL_CLASS_ENUMERATION_H

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Integral_class
{
  std::vector<long> k;
  double energy = 0;
};

inline long gcd_of(const std::vector<long>& k)
{
  long g = 0;
  for(long x : k) g = std::gcd(g, std::labs(x));
  return g;
}

/// k and -k describe the same foliation: keep the one whose first non-zero entry is positive.
inline bool is_canonical_sign(const std::vector<long>& k)
{
  for(long x : k)
    if(x != 0)
      return x > 0;
  return false;
}

inline double class_energy(const Eigen::MatrixXd& G, const std::vector<long>& k)
{
  double e = 0;
  for(std::size_t i = 0; i < k.size(); ++i)
    for(std::size_t j = 0; j < k.size(); ++j)
      e += double(k[i]) * G(i, j) * double(k[j]);
  return e;
}

/// LLL reduction (delta = 0.99) of the lattice Z^n with Gram matrix G; returns the unimodular U
/// whose columns are the reduced basis, so that U^T G U is reduced.
///
/// The Gram-Schmidt coefficients mu and squared lengths b are computed once and then updated by
/// every size reduction and swap (Cohen, A Course in Computational Algebraic Number Theory,
/// algorithm 2.6.3): O(n) per step, where recomputing them costs O(n^3) (cheese.off of CGAL's
/// data, genus 133, took more than 300 s). They are recomputed from U^T G U whenever the
/// updates may have drifted (a squared length that is not positive), and every 4n swaps.
inline Eigen::MatrixXd lll_reduce(const Eigen::MatrixXd& G)
{
  const Eigen::Index n = G.rows();
  Eigen::MatrixXd U = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  auto gram_schmidt = [&]() {
    const Eigen::MatrixXd g = U.transpose() * G * U;
    for(Eigen::Index i = 0; i < n; ++i)
    {
      for(Eigen::Index j = 0; j < i; ++j)
      {
        double s = g(i, j);
        for(Eigen::Index l = 0; l < j; ++l) s -= mu(j, l) * mu(i, l) * b(l);
        mu(i, j) = s / b(j);
      }
      double s = g(i, i);
      for(Eigen::Index l = 0; l < i; ++l) s -= mu(i, l) * mu(i, l) * b(l);
      b(i) = s;
    }
  };
  // column k -= q column l, with mu following
  auto reduce = [&](Eigen::Index k, Eigen::Index l) {
    const double q = std::round(mu(k, l));
    if(q == 0)
      return;
    U.col(k) -= q * U.col(l);
    for(Eigen::Index j = 0; j < l; ++j) mu(k, j) -= q * mu(l, j);
    mu(k, l) -= q;
  };
  auto swap = [&](Eigen::Index k) {
    U.col(k).swap(U.col(k - 1));
    for(Eigen::Index j = 0; j < k - 1; ++j) std::swap(mu(k, j), mu(k - 1, j));
    const double m = mu(k, k - 1);
    const double B = b(k) + m * m * b(k - 1);
    mu(k, k - 1) = m * b(k - 1) / B;
    b(k) = b(k - 1) * b(k) / B;
    b(k - 1) = B;
    for(Eigen::Index i = k + 1; i < n; ++i)
    {
      const double t = mu(i, k);
      mu(i, k) = mu(i, k - 1) - m * t;
      mu(i, k - 1) = t + mu(k, k - 1) * mu(i, k);
    }
  };
  if(n < 2)
    return U;
  gram_schmidt();
  Eigen::Index k = 1;
  long swaps_since_refresh = 0;
  for(long guard = 0; k < n && guard < 1000000; ++guard)
  {
    reduce(k, k - 1);
    if(b(k) < (0.99 - mu(k, k - 1) * mu(k, k - 1)) * b(k - 1))
    {
      swap(k);
      k = std::max<Eigen::Index>(k - 1, 1);
      if(++swaps_since_refresh > 4 * n || !(b(k) > 0) || !(b(k - 1) > 0))
      {
        gram_schmidt();
        swaps_since_refresh = 0;
      }
    }
    else
    {
      for(Eigen::Index l = k - 2; l >= 0; --l) reduce(k, l);
      ++k;
    }
  }
  return U;
}

/// All integer x != 0 with x^T Q x <= radius (Fincke-Pohst), at most `limit` of them, found
/// within `max_nodes` steps of the search tree. Both caps only bite in high dimension (2g in the
/// hundreds), where the search tree can grow exponentially; what was found by then is returned.
inline std::vector<std::vector<long> > fincke_pohst(const Eigen::MatrixXd& Q, double radius, std::size_t limit,
                                                    std::size_t max_nodes = 20000000)
{
  const int n = int(Q.rows());
  // x^T Q x = sum_i q(i,i) (x_i + sum_{j>i} q(i,j) x_j)^2 from the Cholesky factor
  Eigen::MatrixXd R = Q.llt().matrixU();
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n);
  for(int i = 0; i < n; ++i)
  {
    q(i, i) = R(i, i) * R(i, i);
    for(int j = i + 1; j < n; ++j)
      q(i, j) = R(i, j) / R(i, i);
  }
  std::vector<std::vector<long> > out;
  std::vector<long> x(n, 0);
  std::vector<double> remaining(n + 1, 0.0);
  remaining[n] = radius;
  // depth-first from the last coordinate
  std::vector<long> upper(n, 0);
  std::vector<double> center(n, 0.0);
  int i = n - 1;
  auto set_bounds = [&](int l) {
    double c = 0;
    for(int j = l + 1; j < n; ++j) c -= q(l, j) * double(x[j]);
    center[l] = c;
    const double r = std::sqrt(std::max(0.0, remaining[l + 1] / q(l, l)));
    x[l] = long(std::ceil(c - r - 1e-12));
    upper[l] = long(std::floor(c + r + 1e-12));
  };
  set_bounds(i);
  for(std::size_t nodes = 0; nodes < max_nodes; ++nodes)
  {
    if(x[i] > upper[i])
    {
      if(++i == n)
        break;
      ++x[i];
      continue;
    }
    const double t = double(x[i]) - center[i];
    remaining[i] = remaining[i + 1] - q(i, i) * t * t;
    if(remaining[i] < -1e-12 * radius)
    {
      ++x[i];
      continue;
    }
    if(i == 0)
    {
      if(std::any_of(x.begin(), x.end(), [](long v) { return v != 0; }))
      {
        out.push_back(x);
        if(out.size() >= limit)
          break;
      }
      ++x[i];
      continue;
    }
    --i;
    set_bounds(i);
  }
  return out;
}

/// Primitive classes (up to sign) in the box |k_j| <= 2, with their energies.
inline std::vector<Integral_class> classes_in_box(const Eigen::MatrixXd& G)
{
  const int n = int(G.rows());
  std::vector<Integral_class> all;
  std::vector<long> k(n, -2);
  while(true)
  {
    if(is_canonical_sign(k) && gcd_of(k) == 1)
      all.push_back(Integral_class{k, class_energy(G, k)});
    int j = 0;
    while(j < n && k[j] == 2) k[j++] = -2;
    if(j == n) break;
    ++k[j];
  }
  return all;
}

/// Primitive classes (up to sign) of energy at most `energy_factor` x the minimum, by
/// Fincke-Pohst enumeration on the LLL-reduced Gram matrix.
inline std::vector<Integral_class> classes_by_enumeration(const Eigen::MatrixXd& G, double energy_factor)
{
  const int n = int(G.rows());
  const Eigen::MatrixXd U = lll_reduce(G);
  const Eigen::MatrixXd Q = U.transpose() * G * U;
  const std::size_t limit = 2000000;
  auto to_class = [&](const std::vector<long>& x) {
    std::vector<long> k(n, 0);
    for(int i = 0; i < n; ++i)
    {
      double s = 0;
      for(int j = 0; j < n; ++j) s += U(i, j) * double(x[j]);
      k[i] = std::lround(s);
    }
    return k;
  };
  // the shortest vector first: its energy is at most the smallest reduced diagonal entry
  double shortest = Q.diagonal().minCoeff();
  for(const std::vector<long>& x : fincke_pohst(Q, shortest * (1 + 1e-9), limit))
    shortest = std::min(shortest, class_energy(G, to_class(x)));
  std::vector<Integral_class> all;
  for(const std::vector<long>& x : fincke_pohst(Q, energy_factor * shortest * (1 + 1e-9), limit))
  {
    const std::vector<long> k = to_class(x);
    if(is_canonical_sign(k) && gcd_of(k) == 1)
      all.push_back(Integral_class{k, class_energy(G, k)});
  }
  return all;
}

/// The primitive classes (up to sign) of energy at most `energy_factor` x the minimum, lowest
/// first, at most `count` of them. The box holds all the shortest classes for 2g <= 8
/// (conformal_findings.md item 2); beyond, the enumeration is exact and takes milliseconds.
inline std::vector<Integral_class> lowest_energy_classes(const Eigen::MatrixXd& G, std::size_t count,
                                                         double energy_factor)
{
  std::vector<Integral_class> all = G.rows() <= 8 ? classes_in_box(G) : classes_by_enumeration(G, energy_factor);
  std::sort(all.begin(), all.end(), [](const Integral_class& a, const Integral_class& b) {
    return a.energy < b.energy || (a.energy == b.energy && a.k < b.k);
  });
  std::vector<Integral_class> result;
  for(const Integral_class& c : all)
  {
    if(c.energy > energy_factor * all.front().energy * (1 + 1e-12) || result.size() == count)
      break;
    result.push_back(c);
  }
  return result;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_INTEGRAL_CLASS_ENUMERATION_H
