// The structure of a packing (src/analysis/structure.hpp) against exact volumes and the
// known bond order of a crystal and of an ideal gas.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "setup/rng.hpp"
#include "analysis/structure.hpp"

namespace gd {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SphereInCylinder, WholeOutsideAndOnTheAxis) {
  EXPECT_DOUBLE_EQ(sphere_in_cylinder(0.5, 2.0, 3.0), kPi / 6);
  EXPECT_EQ(sphere_in_cylinder(0.5, 3.6, 3.0), 0.0);
  // A sphere on the axis of a narrower cylinder: the sphere less its two caps beyond r,
  // (4 pi / 3) (a^3 - (a^2 - r^2)^(3/2)); the quadrature is split at the tangency, so only
  // rounding is left.
  const double a = 0.5, r = 0.3;
  EXPECT_NEAR(sphere_in_cylinder(a, 0.0, r), 4 * kPi / 3 * (a * a * a - std::pow(a * a - r * r, 1.5)), 1e-12);
  // Off the axis, straddling r, against a brute-force sum over the (y, z) plane: the
  // column through each point of a 2000 x 2000 grid over the sphere's shadow holds
  // 2 sqrt(a^2 - d^2); the grid's error at the two circles' edges is ~1e-5 of the volume.
  auto brute = [&](double s, double rc) {
    const int m = 2000;
    const double h = 2 * a / m;
    double v = 0;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const double y = s - a + (i + 0.5) * h, z = -a + (j + 0.5) * h;
        const double d2 = (y - s) * (y - s) + z * z;
        if (d2 < a * a && y * y + z * z < rc * rc) v += 2 * std::sqrt(a * a - d2) * h * h;
      }
    return v;
  };
  for (const auto& [s, rc] : {std::pair{2.0, 1.8}, {2.0, 2.0}, {2.0, 2.2}, {0.2, 0.4}, {0.3, 0.1}})
    EXPECT_NEAR(sphere_in_cylinder(a, s, rc), brute(s, rc), 3e-5 * kPi / 6) << "s " << s << ", r " << rc;
  // Centred on the cylinder's surface (s = r), less than half is inside: the wall curves away.
  EXPECT_LT(sphere_in_cylinder(a, 2.0, 2.0), kPi / 12);
}

TEST(RadialProfile, ConservesVolumeAndIsFlatInAnIdealGas) {
  const Tube tube{5.0, 20.0};
  Rng rng(3);
  std::vector<double> y, z;
  const double inner = tube.radius - 0.5;
  while (y.size() < 200000) {
    const double a = rng.uniform(-inner, inner), b = rng.uniform(-inner, inner);
    if (a * a + b * b < inner * inner) y.push_back(a), z.push_back(b);
  }
  const double n = double(y.size());
  const RadialProfile p = radial_profile(y, z, tube, 0.0, 0, 0, 0.5, 2.0);
  ASSERT_EQ(p.phi.size(), 10u);
  EXPECT_DOUBLE_EQ(p.edges.back(), tube.radius);
  // Every grain's volume is counted once: the whole cylinder's phi to rounding.
  // (200,000 equal terms summed: rounding ~1e-12 relative.)
  EXPECT_NEAR(p.phi_all, n * kPi / 6 / (kPi * 25 * 20), 1e-10 * p.phi_all);
  // The shells' volumes add up to the grains' volume.
  double sum = 0;
  for (std::size_t k = 0; k < p.phi.size(); ++k)
    sum += p.phi[k] * kPi * (p.edges[k + 1] * p.edges[k + 1] - p.edges[k] * p.edges[k]) * tube.length;
  EXPECT_NEAR(sum, n * kPi / 6, 1e-9 * n);
  // Centres uniform in rho < 4.5: flat at n (pi/6) / (pi 4.5^2 Lx) up to 4 from the axis,
  // to the shells' counting noise (~20,000 centres in one: 0.7%); none in the last shell's outer part.
  const double flat = n * kPi / 6 / (kPi * inner * inner * tube.length);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_NEAR(p.phi[k], flat, 0.04 * flat) << "shell " << k;
  EXPECT_LT(p.phi[9], 0.5 * flat);
  EXPECT_NEAR(p.phi_core, flat, 0.02 * flat);
  EXPECT_DOUBLE_EQ(p.core_radius, 3.0);
  // An intruder's volume is left out of the space: the whole cylinder's phi as the grain
  // count of docs/MODEL.md counts it.
  const RadialProfile q = radial_profile(y, z, tube, 3.0, 0.0, 0.0, 0.5, 2.0);
  EXPECT_NEAR(q.phi_all, n * kPi / 6 / (kPi * 25 * 20 - kPi / 6 * 27), 1e-10 * q.phi_all);
  EXPECT_GT(q.phi[0], p.phi[0] * 1.05);  // the intruder took space from the inner shells
}

// fcc with neighbours at distance 1 (cube edge sqrt 2) in a cube of 6^3 cells.
void fcc_cluster(std::vector<double>& x, std::vector<double>& y, std::vector<double>& z) {
  const double a = std::sqrt(2.0);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)
        for (const auto& b : basis) {
          x.push_back(20.0 + a * (i + b[0]));
          y.push_back(a * (j + b[1] - 3));
          z.push_back(a * (k + b[2] - 3));
        }
}

TEST(BondOrder, CrystalAgainstIdealGas) {
  const Tube tube{20.0, 40.0};
  std::vector<double> x, y, z;
  fcc_cluster(x, y, z);
  const BondOrder c = bond_order(x, y, z, tube);
  // fcc: Q6 = 0.57452 (Steinhardt, Nelson & Ronchetti 1983); every bond is one of the
  // twelve directions, each as often in a cube, so all bonds together give it exactly.
  EXPECT_NEAR(c.q6_global, 0.57452, 1e-4);
  EXPECT_GT(c.crystal_fraction, 0.6);  // the interior; the surface grains have fewer bonds
  EXPECT_LT(c.bonds_per_grain, 12.0);
  EXPECT_GT(c.bonds_per_grain, 9.0);
  // An ideal gas at about one grain per unit volume: no order.
  Rng rng(5);
  std::vector<double> gx, gy, gz;
  while (gx.size() < 20000) {
    const double a = rng.uniform(-10, 10), b = rng.uniform(-10, 10);
    if (a * a + b * b < 100) gx.push_back(rng.uniform(0, 40)), gy.push_back(a), gz.push_back(b);
  }
  const BondOrder g = bond_order(gx, gy, gz, tube);
  EXPECT_LT(g.q6_global, 0.05);
  EXPECT_LT(g.crystal_fraction, 0.02);
  EXPECT_GT(g.bonds_per_grain, 5.0);
}

TEST(BondOrder, BondsAcrossThePeriodicEnd) {
  const Tube tube{5.0, 10.0};
  const std::vector<double> x{0.2, 9.7, 5.0}, y{0, 0, 0}, z{0, 0, 0};
  EXPECT_NEAR(bond_order(x, y, z, tube).bonds_per_grain, 2.0 / 3.0, 1e-15);  // 0.2 and 9.7 only
}

}  // namespace
}  // namespace gd
