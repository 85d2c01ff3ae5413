// The thin-plate term of the global fit (internal/thin_plate_matrix.h): its sum-of-squares form
// equals the quadrature matrix, keeps the energy of thin elements, and on an element one tick
// wide still gives a symmetric semidefinite block (the product C K C^T did not: a botijo fit
// failed on the indefinite normal equations it made).
#include <CGAL/T_spline_fitting/internal/thin_plate_matrix.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>

namespace I = CGAL::T_spline_fitting::internal;

namespace {

// Blossom of t^k (k <= 3) at the three arguments x: the Bezier ordinates of t^k on an interval.
double monomial_blossom(int k, double x0, double x1, double x2)
{
  switch(k)
  {
  case 0: return 1;
  case 1: return (x0 + x1 + x2) / 3;
  case 2: return (x0 * x1 + x0 * x2 + x1 * x2) / 3;
  default: return x0 * x1 * x2;
  }
}

// int_a^(a + h) d^r(t^k) d^r(t^m) dt, by 4-point Gauss quadrature in the local variable.
double monomial_gram(int r, int k, int m, double a, double h)
{
  auto derivative = [r](int p, double t) {
    double c = 1;
    for(int i = 0; i < r; ++i)
      c *= double(p - i);
    return p < r ? 0.0 : c * std::pow(t, p - r);
  };
  const double s = std::sqrt(6.0 / 5), x[4] = {-std::sqrt(3.0 / 7 + 2.0 / 7 * s), -std::sqrt(3.0 / 7 - 2.0 / 7 * s),
                                               std::sqrt(3.0 / 7 - 2.0 / 7 * s), std::sqrt(3.0 / 7 + 2.0 / 7 * s)};
  const double w[4] = {(18 - std::sqrt(30.0)) / 36, (18 + std::sqrt(30.0)) / 36, (18 + std::sqrt(30.0)) / 36,
                       (18 - std::sqrt(30.0)) / 36};
  double sum = 0;
  for(int q = 0; q < 4; ++q)
  {
    const double t = a + h * 0.5 * (x[q] + 1);
    sum += 0.5 * w[q] * derivative(k, t) * derivative(m, t);
  }
  return h * sum;
}

} // namespace

TEST(ThinPlate, SumOfSquaresEqualsTheQuadratureMatrix)
{
  const Eigen::Matrix<double, 16, 16> identity = Eigen::Matrix<double, 16, 16>::Identity();
  for(const auto& size : {std::array<double, 2>{{1, 1}}, std::array<double, 2>{{0.25, 3}}, std::array<double, 2>{{7, 0.01}}})
  {
    const I::Matrix16 k = I::thin_plate_matrix(size[0], size[1]);
    const Eigen::MatrixXd block = I::thin_plate_block(identity, I::thin_plate_row_weights(size[0], size[1]));
    EXPECT_LE((block - k).norm(), 1e-12 * k.norm()) << size[0] << " x " << size[1];
  }
  // Affine functions have no energy: the factor vanishes on them up to round-off.
  Eigen::Matrix<double, 16, 1> affine;
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      affine[i + 4 * j] = 1 + 2 * i / 3.0 - 5 * j / 3.0;
  EXPECT_LE((I::thin_plate_factor() * affine).norm(), 1e-13 * affine.norm());
}

namespace {

// The extraction of element [a, a + hx] x [0, 1] for the "blending functions" t^k B_j(v),
// k, j = 0..3 (row k + 4 j): their Bezier ordinates, nearly affine across a thin element.
Eigen::Matrix<double, 16, 16> monomial_extraction(double a, double hx)
{
  Eigen::Matrix<double, 16, 16> c = Eigen::Matrix<double, 16, 16>::Zero();
  for(int k = 0; k < 4; ++k)
    for(int j = 0; j < 4; ++j)
      for(int i = 0; i < 4; ++i)
        c(k + 4 * j, i + 4 * j) = monomial_blossom(k, i > 0 ? a + hx : a, i > 1 ? a + hx : a, i > 2 ? a + hx : a);
  return c;
}

// Their thin-plate energies on that element: u-integrals on [a, a + hx] times the v Gram matrices.
Eigen::MatrixXd monomial_energies(double a, double hx)
{
  const std::array<Eigen::Matrix4d, 3>& g = I::bernstein_gram_matrices();
  Eigen::MatrixXd exact(16, 16);
  for(int k = 0; k < 4; ++k)
    for(int j = 0; j < 4; ++j)
      for(int m = 0; m < 4; ++m)
        for(int l = 0; l < 4; ++l)
          exact(k + 4 * j, m + 4 * l) = monomial_gram(2, k, m, a, hx) * g[0](j, l) +
                                        2 * monomial_gram(1, k, m, a, hx) * g[1](j, l) +
                                        monomial_gram(0, k, m, a, hx) * g[2](j, l);
  return exact;
}

} // namespace

TEST(ThinPlate, ThinElementsKeepTheirEnergy)
{
  // 2^-20 wide: hy / hx^3 is about 1e18; the product with the 16 x 16 matrix is a difference of
  // numbers that large.
  const double a = 0.5, hx = std::ldexp(1.0, -20);
  const Eigen::Matrix<double, 16, 16> c = monomial_extraction(a, hx);
  const Eigen::MatrixXd exact = monomial_energies(a, hx);
  const Eigen::MatrixXd block = I::thin_plate_block(c, I::thin_plate_row_weights(hx, 1));
  const Eigen::MatrixXd naive = c * I::thin_plate_matrix(hx, 1) * c.transpose();
  EXPECT_LE((block - exact).norm(), 1e-3 * exact.norm());
  EXPECT_GT((naive - exact).norm(), 1e3 * (block - exact).norm());
}

TEST(ThinPlate, AnElementOneTickWideGivesASymmetricSemidefiniteBlock)
{
  // 2^-31 wide, as the refinement made on botijo: its extraction no longer resolves the energy
  // (the second differences of the ordinates are below their round-off), but the block must stay
  // a Gram matrix, or the normal equations become indefinite.
  const double hx = std::ldexp(1.0, -31);
  const Eigen::Matrix<double, 16, 16> c = monomial_extraction(0.5, hx);
  const Eigen::MatrixXd block = I::thin_plate_block(c, I::thin_plate_row_weights(hx, 1));
  EXPECT_LE((block - block.transpose()).norm(), 1e-14 * block.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(block);
  EXPECT_GE(eigen.eigenvalues()[0], -1e-12 * eigen.eigenvalues()[15]);
  const Eigen::MatrixXd naive = c * I::thin_plate_matrix(hx, 1) * c.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> naive_eigen(0.5 * (naive + naive.transpose()));
  EXPECT_LT(naive_eigen.eigenvalues()[0], -1e-3 * naive_eigen.eigenvalues()[15]);
}
