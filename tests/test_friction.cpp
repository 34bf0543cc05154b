// Friction (contact.friction > 0): the tangential law against the two-grain analytic case,
// the exact antisymmetry of a pair, energy only dissipated, the angular momentum about the
// axis conserved, the engine's histories (carried across rebuilds and re-sorts by ids)
// against a plain O(N^2) step that keeps them in a map by ids, and restarts bit for bit.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <map>
#include <utility>

#include "kernels/friction.hpp"
#include "sim/observables.hpp"
#include "io/pack_file.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

// Two grains' contact (diameter 1): side a at separation d and relative velocity dv from b.
ContactPair pair(const SpinSide& a, const SpinSide& b, const double d[3], const double dv[3]) {
  return {1.0, a, b, {d[0], d[1], d[2]}, {dv[0], dv[1], dv[2]}};
}

ContactLaw friction_law(double mu) {
  ContactLaw law{1.0, 0.0};
  law.mu = mu;
  law.kt = 2.0 / 7.0;
  law.gamma_t = 0.0;
  return law;
}

// Two grains held at a fixed overlap delta along z, i sliding past j along x at speed u:
// the history grows by u dt a step, so f_t = -kt n u dt (stick) until kt xi reaches
// mu k delta; from then on |f_t| = mu k delta exactly (slip), the spring held at
// mu k delta / kt.
TEST(FrictionLaw, StickThenSlipAtMuTimesTheNormalForce) {
  const ContactLaw law = friction_law(0.3);
  const double delta = 0.01, u = 1e-3, dt = 0.01;
  const double d[3] = {0, 0, 1.0 - delta}, dv[3] = {u, 0, 0};
  const SpinSide a{0.5, {0, 0, 0}}, b{0.5, {0, 0, 0}};
  double xi[3] = {0, 0, 0};
  const double fn = law.k * delta, slip = law.mu * fn;
  const int stick_steps = int(slip / (law.kt * u * dt));  // 10.5 -> the 11th step slips
  for (int n = 1; n <= 40; ++n) {
    double f[3] = {0, 0, 0}, ti[3] = {0, 0, 0}, tj[3] = {0, 0, 0};
    ASSERT_TRUE(frictional_contact(law, pair(a, b, d, dv), xi, {true, dt}, {f, ti, tj}));
    EXPECT_NEAR(f[2], fn, 1e-15);  // the normal force is the spring's
    if (n <= stick_steps) {
      EXPECT_NEAR(f[0], -law.kt * n * u * dt, 1e-15) << "step " << n;
      EXPECT_NEAR(xi[0], n * u * dt, 1e-15);
    } else {
      EXPECT_NEAR(f[0], -slip, 1e-15) << "step " << n;
      EXPECT_NEAR(xi[0], slip / law.kt, 1e-15);
    }
    EXPECT_EQ(f[1], 0.0);
    // torques -(a - delta / 2) n x f_t on both, about y
    EXPECT_NEAR(ti[1], -(0.5 - 0.5 * delta) * f[0], 1e-15);
    EXPECT_EQ(ti[1], tj[1]);
  }
  // Apart, the history is forgotten.
  const double far[3] = {0, 0, 1.2};
  double f[3] = {0, 0, 0};
  EXPECT_FALSE(frictional_contact(law, pair(a, b, far, dv), xi, {true, dt}, {f, nullptr, nullptr}));
  EXPECT_EQ(xi[0], 0.0);
  EXPECT_EQ(f[0], 0.0);
}

// At the Coulomb bound itself: springs stretched to within a relative 1e-11 of mu |f_n| /
// kt on either side (no sliding velocity, so f_t = -kt xi). Whatever the law skips for
// contacts that surely stick, none ends above the bound (beyond the roundings of |f_t|),
// those clearly below keep their spring, those clearly above slip to the bound.
TEST(FrictionLaw, NeverAboveTheCoulombBoundNearIt) {
  ContactLaw law{1.0, 0.1};
  law.mu = 0.3, law.kt = 2.0 / 7.0, law.gamma_t = 0.05;
  test::Gauss g(11);
  const SpinSide a{0.5, {0, 0, 0}}, b{0.5, {0, 0, 0}};
  for (int trial = 0; trial < 4000; ++trial) {
    const double delta = 0.02 * std::abs(g()) + 1e-4;
    const double d[3] = {0, 0, 1.0 - delta}, dv[3] = {0, 0, 0};
    const double f_slip = law.mu * (law.k * (1.0 - d[2]));  // the law's overlap, rounded alike
    const double excess = 1e-11 * (2.0 * (trial % 101) / 100.0 - 1.0);  // -1e-11 .. 1e-11
    const double angle = 0.01 * trial;
    const double m = f_slip / law.kt * (1.0 + excess);
    double xi[3] = {m * std::cos(angle), m * std::sin(angle), 0};
    const double xi0 = xi[0], xi1 = xi[1];
    double f[3] = {0, 0, 0};
    ASSERT_TRUE(frictional_contact(law, pair(a, b, d, dv), xi, {false, 0.005}, {f, nullptr, nullptr}));
    const double ft = std::hypot(f[0], f[1]);
    ASSERT_LE(ft, f_slip * (1.0 + 1e-15)) << "trial " << trial << ", excess " << excess;
    if (excess < -1e-13) {
      EXPECT_EQ(xi[0], xi0);
      EXPECT_EQ(xi[1], xi1);
    }
    if (excess > 1e-13) {
      EXPECT_NEAR(ft, f_slip, 1e-15 * f_slip) << "trial " << trial;
    }
  }
}

// Two grains rolling on each other without sliding: the surfaces at the contact move
// together, so no tangential force builds up.
TEST(FrictionLaw, RollingWithoutSlidingCarriesNoTangentialForce) {
  const ContactLaw law = friction_law(0.5);
  const double d[3] = {0, 0, 0.99}, dv[3] = {1e-3, 0, 0};
  // The surface of i (above j) at the contact moves at v_x - a_i w_y: zero for w_y = 2e-3.
  const SpinSide a{0.5, {0, 2e-3, 0}}, b{0.5, {0, 0, 0}};
  double xi[3] = {0, 0, 0};
  for (int n = 0; n < 20; ++n) {
    double f[3] = {0, 0, 0};
    frictional_contact(law, pair(a, b, d, dv), xi, {true, 0.01}, {f, nullptr, nullptr});
    EXPECT_NEAR(f[0], 0.0, 1e-18);
  }
}

// Grain j's side of a contact gives exactly -f and keeps exactly -xi, whatever the inputs:
// every grain sums its own row, and momentum is conserved to the last bit.
TEST(FrictionLaw, TheTwoSidesOfAContactAreExactOpposites) {
  ContactLaw law{1.0, 0.1};
  law.mu = 0.4, law.kt = 0.3, law.gamma_t = 0.05;
  test::Gauss g(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const double d[3] = {0.3 * g(), 0.3 * g(), 0.3 * g()};
    const double md[3] = {-d[0], -d[1], -d[2]};
    const double dv[3] = {g(), g(), g()}, mdv[3] = {-dv[0], -dv[1], -dv[2]};
    const SpinSide a{0.5, {g(), g(), g()}}, b{0.5, {g(), g(), g()}};
    double xi[3] = {0.1 * g(), 0.1 * g(), 0.1 * g()}, mxi[3] = {-xi[0], -xi[1], -xi[2]};
    double f[3] = {0, 0, 0}, mf[3] = {0, 0, 0}, ti[3] = {0, 0, 0}, tj[3] = {0, 0, 0};
    const bool update = trial % 2 == 0;
    frictional_contact(law, pair(a, b, d, dv), xi, {update, 0.005}, {f, ti, nullptr});
    frictional_contact(law, pair(b, a, md, mdv), mxi, {update, 0.005}, {mf, tj, nullptr});
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(mf[c], -f[c]) << "trial " << trial;
      ASSERT_EQ(mxi[c], -xi[c]) << "trial " << trial;
      ASSERT_EQ(tj[c], ti[c]) << "trial " << trial;  // equal radii: equal torques
    }
  }
}

EngineParams frictional_params(double mu, double zeta) {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{3.0, 8.0};
  p.law = ContactLaw{1.0, zeta};
  p.law.mu = mu;
  p.law.kt = 2.0 / 7.0;
  p.law.gamma_t = 0.5 * zeta;
  p.dt = 0.005;
  return p;
}

// A dense packing stirred with random velocities and spins.
System stirred(const EngineParams& p, std::uint64_t seed, double vmax = 0.1) {
  const Cylinder& cyl = p.cylinder;
  auto [g, in] = random_placement(cyl, grain_count(0.62, cyl.radius, cyl.length, 2.0), 2.0, seed);
  FireParams fp;
  fp.force_tolerance = 1e-4;
  fp.max_iterations = 2000;
  fire_minimize(cyl, g, in, fp);
  g.set_spin(true);
  Rng rng(seed + 3);
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (Doubles* v : {&g.vx, &g.vy, &g.vz}) (*v)[i] = rng.uniform(-vmax, vmax);
    for (Doubles* w : {&g.wx, &g.wy, &g.wz}) (*w)[i] = rng.uniform(-2 * vmax, 2 * vmax);
  }
  in.wx = vmax;
  return System(p, std::move(g), in);
}

// L_x = sum (y p_z - z p_y) + I w_x: the smooth wall's forces are radial, so they exert
// no torque about the axis; a contact's force and its two torques have zero total moment
// (the lever arms a - delta / 2 add up to r). Velocity Verlet's kicks and drifts each keep
// L exactly, so what is left is rounding.
double axial_angular_momentum(const System& s) {
  const Grains& g = s.grains();
  const Intruder& in = s.intruder();
  const double I = sphere_inertia(1.0, 1.0);
  double L = in.mass * (in.y * in.vz - in.z * in.vy) + sphere_inertia(in.mass, in.diameter) * in.wx;
  for (std::size_t i = 0; i < g.size(); ++i) L += g.y[i] * g.vz[i] - g.z[i] * g.vy[i] + I * g.wx[i];
  return L;
}

TEST(Friction, AngularMomentumAboutTheAxisIsConserved) {
  System s = stirred(frictional_params(0.3, 0.1), 21);
  const double L0 = axial_angular_momentum(s);
  double scale = 0;  // the size of the terms: |L| alone may be small by cancellation
  for (std::size_t i = 0; i < s.grains().size(); ++i) scale += std::abs(s.grains().y[i] * s.grains().vz[i]);
  for (int k = 0; k < 10; ++k) {
    s.advance(200);
    EXPECT_NEAR(axial_angular_momentum(s), L0, 1e-12 * scale) << "after " << s.steps() << " steps";
  }
  EXPECT_GT(s.rebuilds(), 3);
}

// With dashpots and sliding, the total energy (translation, rotation, normal and
// tangential springs) only falls. Without dashpots and with a friction coefficient too
// large to slip it is not exactly conserved either: the incremental tangential spring is
// not a potential once the contact normal turns (its history is turned with it, length
// kept), and a contact that opens loses its spring's energy. Both are small beside the
// energy the contacts exchange, which the bookkeeping must follow: leaving out the spins'
// or the tangential springs' energy breaks the bound.
TEST(Friction, EnergyIsOnlyDissipated) {
  const System start = stirred(frictional_params(0.3, 0.1), 22);
  System s = start;
  double e = energies(s).total();
  for (int k = 0; k < 20; ++k) {
    s.advance(100);
    const double next = energies(s).total();
    EXPECT_LE(next, e + 1e-12) << "after " << s.steps() << " steps";
    e = next;
  }
  const Energies e0 = energies(start);
  EXPECT_GT(e, 0.0);
  EXPECT_GT(e0.total() - e, 0.2 * (e0.kinetic + e0.rotational)) << "too little dissipated";

  System c = stirred(frictional_params(1e6, 0.0), 23, 0.002);
  const Energies c0 = energies(c);
  double worst = 0, mobile = 0;  // the energy in motion and in the tangential springs
  for (int k = 0; k < 20; ++k) {
    c.advance(100);
    const Energies ek = energies(c);
    worst = std::max(worst, std::abs(ek.total() - c0.total()));
    mobile = std::max(mobile, ek.kinetic + ek.rotational + ek.tangential);
  }
  const Energies c1 = energies(c);
  std::printf("sticking, undamped: largest change of E %.3e against %.3e in motion and tangential "
              "springs (now: kinetic %.3e rotational %.3e tangential %.3e)\n",
              worst, mobile, c1.kinetic, c1.rotational, c1.tangential);
  EXPECT_GT(c1.tangential, 0.1 * c1.kinetic);  // the tangential springs hold energy
  EXPECT_GT(c1.rotational, 0.1 * c1.kinetic);
  EXPECT_LT(worst, 0.1 * mobile);
}

// The plain step with friction: grains in id order, every pair of the O(N^2) loop, the
// histories in a map by (id, partner id), the intruder as partner 0, the smooth wall.
struct FrictionReference {
  Grains g;
  Intruder in;
  std::map<std::pair<int, int>, std::array<double, 3>> xi;

  void forces(const EngineParams& p) {
    const Cylinder& cyl = p.cylinder;
    const std::size_t n = g.size();
    for (std::size_t i = 0; i < n; ++i) g.fx[i] = g.fy[i] = g.fz[i] = g.tx[i] = g.ty[i] = g.tz[i] = 0;
    in.fx = p.external_force, in.fy = in.fz = 0, in.tx = in.ty = in.tz = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const SpinSide si{0.5, {g.wx[i], g.wy[i], g.wz[i]}};
      double f[3] = {0, 0, 0}, t[3] = {0, 0, 0};
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        const double d[3] = {cyl.min_image(g.x[i] - g.x[j]), g.y[i] - g.y[j], g.z[i] - g.z[j]};
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] >= 1.0) {  // apart: no history (and no map entry)
          xi.erase({g.id[i], g.id[j]});
          continue;
        }
        const double dv[3] = {g.vx[i] - g.vx[j], g.vy[i] - g.vy[j], g.vz[i] - g.vz[j]};
        const SpinSide sj{0.5, {g.wx[j], g.wy[j], g.wz[j]}};
        auto& h = xi[{g.id[i], g.id[j]}];
        frictional_contact(p.law, pair(si, sj, d, dv), h.data(), {true, p.dt}, {f, t, nullptr});
      }
      wall_contact(p.law, cyl.radius, 0.5, {g.y[i], g.z[i], g.vy[i], g.vz[i]}, f[1], f[2]);
      const double q[6] = {g.x[i], g.y[i], g.z[i], g.vx[i], g.vy[i], g.vz[i]};
      const double w[3] = {g.wx[i], g.wy[i], g.wz[i]};
      double fi[3] = {0, 0, 0}, t_in[3] = {0, 0, 0}, t_g[3] = {0, 0, 0};
      frictional_contact(p.law, intruder_grain_pair(cyl, in, q, w), xi[{g.id[i], 0}].data(), {true, p.dt},
                         {fi, t_in, t_g});
      g.fx[i] = f[0] - fi[0], g.fy[i] = f[1] - fi[1], g.fz[i] = f[2] - fi[2];
      g.tx[i] = t[0] + t_g[0], g.ty[i] = t[1] + t_g[1], g.tz[i] = t[2] + t_g[2];
      in.fx += fi[0], in.fy += fi[1], in.fz += fi[2];
      in.tx += t_in[0], in.ty += t_in[1], in.tz += t_in[2];
    }
    wall_force_intruder(p.law, cyl, in);
  }

  void step(const EngineParams& p) {
    const double h = 0.5 * p.dt, I = sphere_inertia(1.0, 1.0);
    auto kick = [&] {
      for (std::size_t k = 0; k < g.size(); ++k) {
        g.vx[k] += h * g.fx[k], g.vy[k] += h * g.fy[k], g.vz[k] += h * g.fz[k];
        g.wx[k] += h * g.tx[k] / I, g.wy[k] += h * g.ty[k] / I, g.wz[k] += h * g.tz[k] / I;
      }
      const double I0 = sphere_inertia(in.mass, in.diameter);
      in.vx += h * in.fx / in.mass, in.vy += h * in.fy / in.mass, in.vz += h * in.fz / in.mass;
      in.wx += h * in.tx / I0, in.wy += h * in.ty / I0, in.wz += h * in.tz / I0;
    };
    kick();
    for (std::size_t k = 0; k < g.size(); ++k)
      g.x[k] += p.dt * g.vx[k], g.y[k] += p.dt * g.vy[k], g.z[k] += p.dt * g.vz[k];
    in.x += p.dt * in.vx, in.y += p.dt * in.vy, in.z += p.dt * in.vz;
    forces(p);
    kick();
  }
};

// The engine keeps each history beside its list entry and moves it by ids at every
// rebuild (grains re-sorted, lists rebuilt); the reference never rebuilds anything.
// Stirred hard, the lists are rebuilt every few steps; the trajectories must stay
// together to rounding.
TEST(Friction, HistoriesCarriedAcrossRebuildsMatchAPlainStep) {
  EngineParams p = frictional_params(0.3, 0.1);
  p.external_force = 0.5;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    System s = stirred(p, 24, 0.3);
    FrictionReference r{in_id_order(s.grains()), s.intruder(), {}};
    r.g.spin = true;  // (in_id_order copies the spin arrays)
    // The engine's starting forces are those of the given state without history: so are
    // the reference's (all histories zero, the first step's update starts them).
    const long rebuilds0 = s.rebuilds();
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
      s.step();
      r.step(p);
      const Grains e = in_id_order(s.grains());
      for (std::size_t i = 0; i < e.size(); ++i) {
        worst = std::max({worst, std::abs(p.cylinder.min_image(e.x[i] - r.g.x[i])),
                          std::abs(e.y[i] - r.g.y[i]), std::abs(e.wx[i] - r.g.wx[i]),
                          std::abs(e.wz[i] - r.g.wz[i])});
      }
    }
    std::printf("threads %d: %ld rebuilds, largest difference %.2e\n", threads,
                s.rebuilds() - rebuilds0, worst);
    EXPECT_GT(s.rebuilds() - rebuilds0, 10);
    EXPECT_LT(worst, 1e-10);
    std::size_t held = 0;
    for (const auto& [key, h] : r.xi) held += h[0] != 0 || h[1] != 0 || h[2] != 0;
    EXPECT_GT(held, 100u);
  }
  omp_set_num_threads(omp_get_num_procs());
}

// A restart state carries the spins and the histories: the run continues bit for bit.
TEST(Friction, RestartContinuesBitForBit) {
  EngineParams p = frictional_params(0.3, 0.1);
  p.external_force = 0.5;
  System whole = stirred(p, 25, 0.2);
  System first = whole;
  whole.advance(1500);
  first.advance(677);
  const RestartState saved = first.restart_state();
  ASSERT_GT(saved.history.size(), 100u);
  System resumed(p, saved);
  EXPECT_EQ(resumed.hash(), first.hash());
  resumed.advance(1500 - 677);
  EXPECT_EQ(resumed.hash(), whole.hash());
  EXPECT_GT(whole.rebuilds(), 5);
  // The hash covers the histories: a restart without them is a different state.
  RestartState bare = saved;
  bare.history = {};
  EXPECT_NE(System(p, bare).hash(), first.hash());
}

}  // namespace
}  // namespace gd
