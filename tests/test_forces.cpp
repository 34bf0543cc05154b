// The engine's forces, with the wall and the intruder, against the plain O(N^2)
// double-precision loops of tests/reference.hpp that write the law of docs/MODEL.md out again.
//
// Tolerance: each force component is a sum of terms of both signs, so its rounding
// error scales with the sum of the magnitudes of its terms, not with the result (which
// may cancel to near zero). We require |f - f_ref| <= 1e-12 * sum_j |f_ij|: a few
// hundred ulps of the largest term, far above rounding (about 1e-15) and far below
// any error in the law (which would be of order one).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference.hpp"
#include <fmt/core.h>

#include "config/config.hpp"
#include "setup/packing.hpp"
#include "engine_defaults.hpp"
#include "support.hpp"

namespace gd {
namespace {

using test::reference_forces;
using test::ReferenceForces;

// The engine's forces on the state of `s` against the reference; returns the number of
// grains in contact with something.
int expect_reference_forces(const System& s) {
  const ReferenceForces r = reference_forces(s.params(), s.grains(), s.intruder());
  const Grains& sg = s.grains();
  int touched = 0;
  for (std::size_t i = 0; i < sg.size(); ++i) {
    const int a = sg.id[i] - 1;
    const double tol = 1e-12 * r.scale[a];
    EXPECT_NEAR(sg.fx[i], r.fx[a], tol) << "grain id " << sg.id[i];
    EXPECT_NEAR(sg.fy[i], r.fy[a], tol) << "grain id " << sg.id[i];
    EXPECT_NEAR(sg.fz[i], r.fz[a], tol) << "grain id " << sg.id[i];
    touched += r.scale[a] > 0;
  }
  const double itol = 1e-12 * r.iscale;
  EXPECT_NEAR(s.intruder().fx, r.ix, itol);
  EXPECT_NEAR(s.intruder().fy, r.iy, itol);
  EXPECT_NEAR(s.intruder().fz, r.iz, itol);
  return touched;
}

EngineParams random_case_params() {
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{4.0, 10.0};
  p.law = ContactLaw{1.0, 0.3};
  p.external_force = 0.25;
  return p;
}

TEST(ForcesVsReference, EveryGrainAndTheIntruder) {
  const EngineParams p = random_case_params();
  Grains g = test::random_grains(p.cylinder, 650, 0.5, 11);
  // Grains pressed into the wall, one with its centre beyond the wall.
  for (int i = 0; i < 4; ++i) g.y[i] = p.cylinder.radius - 0.3 + 0.2 * i, g.z[i] = 0.1 * i;
  Intruder in = test::make_intruder(3.0, 0.4, 0.5, -0.3);  // straddles the periodic boundary
  in.vx = 0.2, in.vy = -0.1;
  System s(p, std::move(g), in);
  EXPECT_GT(expect_reference_forces(s), 600);
  EXPECT_GT(s.intruder_near().size(), 20u);
}

TEST(ForcesVsReference, IntruderPressedIntoTheWall) {
  // The intruder overlaps the wall by 0.15 at an angle, moving outward and along the axis,
  // among grains (its wall force, spring and dashpot, adds to the grains' push).
  EngineParams p = random_case_params();
  p.counterforce = true;
  Grains g = test::random_grains(p.cylinder, 500, 0.5, 12);
  const double D = 3.0, rho = p.cylinder.radius - 0.5 * D + 0.15, angle = 2.2;
  Intruder in = test::make_intruder(D, 6.0, rho * std::cos(angle), rho * std::sin(angle));
  in.vx = 0.1, in.vy = 0.3 * std::cos(angle), in.vz = 0.3 * std::sin(angle) + 0.05;
  System s(p, std::move(g), in);
  EXPECT_GT(expect_reference_forces(s), 400);
  EXPECT_GT(s.intruder_near().size(), 5u);
  // The wall's part alone (a grain far away), by hand: along the inward normal -(cos, sin)
  // the intruder moves at vn = -(vy cos + vz sin) < 0, so the dashpot adds to the spring.
  EngineParams alone = p;
  alone.counterforce = false;
  alone.external_force = 0;
  System wall_only(alone, test::make_grains({{1.0, 0, 0, 0, 0, 0}}), in);
  const double vn = -(in.vy * std::cos(angle) + in.vz * std::sin(angle));  // along the inward normal
  const double f = p.law.k * 0.15 - p.law.zeta * vn;
  EXPECT_NEAR(wall_only.intruder().fy, -f * std::cos(angle), 1e-14);
  EXPECT_NEAR(wall_only.intruder().fz, -f * std::sin(angle), 1e-14);
  EXPECT_EQ(wall_only.intruder().fx, 0.0);
  EXPECT_GT(std::abs(s.intruder().fy - wall_only.intruder().fy), 0.01);  // the grains push too
}

TEST(WallForce, SpringDashpotAgainstAnInfiniteMass) {
  // One grain overlapping the wall by delta, moving outward at speed u along the normal.
  EngineParams p = test::default_engine();
  p.cylinder = Cylinder{5.0, 12.0};
  p.law = ContactLaw{2.0, 0.7};
  const double delta = 0.05, u = 0.3, angle = 0.6;
  const double rho = p.cylinder.radius - 0.5 + delta;
  Grains g = test::make_grains({{3.0, rho * std::cos(angle), rho * std::sin(angle),
                                 0.1, u * std::cos(angle), u * std::sin(angle)}});
  System s(p, std::move(g), test::make_intruder(1.0, 9.0));
  // Inward normal n = -(cos, sin); v . n = -u; f = (k delta - zeta (v . n)) n.
  const double f = p.law.k * delta + p.law.zeta * u;
  EXPECT_NEAR(s.grains().fy[0], -f * std::cos(angle), 1e-15);
  EXPECT_NEAR(s.grains().fz[0], -f * std::sin(angle), 1e-15);
  EXPECT_EQ(s.grains().fx[0], 0.0);  // smooth: no axial force
}

// system.wall_contact by hand: with the contact at the surface a particle of radius a at
// distance rho from the axis overlaps the wall by rho + a - R; with it at the centre the
// wall's surface is half a grain further out, rho + a - (R + 1/2), a grain's centre meeting
// R. Grains at rest: the force is k times the overlap along the inward normal, or none.
TEST(WallForce, ContactAtTheSurfaceOrAtTheCentre) {
  auto config = [](const char* where) {
    return parse_config(fmt::format("[system]\nphi = 0.6\nintruder_diameter = 3\nradius = 7.5\n"
                                    "length = 12\nwall_contact = \"{}\"\n[drive]\nforce = 0\n"
                                    "[run]\nsteps = 1\n", where), "t");
  };
  const double angle = 0.4;
  auto radial_force = [&](const Config& c, double grain_rho, double intruder_rho) {
    Grains g = test::make_grains({{3.0, grain_rho * std::cos(angle), grain_rho * std::sin(angle), 0, 0, 0}});
    const Intruder in = test::make_intruder(3.0, 9.0, -intruder_rho * std::cos(angle), -intruder_rho * std::sin(angle));
    const System s(c.engine_params(), std::move(g), in);
    // Outward components: the grain's along (cos, sin), the intruder's along -(cos, sin).
    return std::pair{s.grains().fy[0] * std::cos(angle) + s.grains().fz[0] * std::sin(angle),
                     -(s.intruder().fy * std::cos(angle) + s.intruder().fz * std::sin(angle))};
  };
  const Config surface = config("surface"), centre = config("centre");
  EXPECT_EQ(surface.cylinder().radius, 7.5);
  EXPECT_EQ(centre.cylinder().radius, 8.0);
  // Grain at 7.3, intruder (D 3) at 6.2: overlaps 0.3 and 0.2 at the surface, none at the centre.
  auto [g1, i1] = radial_force(surface, 7.3, 6.2);
  EXPECT_NEAR(g1, -0.3, 1e-12);
  EXPECT_NEAR(i1, -0.2, 1e-12);
  auto [g2, i2] = radial_force(centre, 7.3, 6.2);
  EXPECT_EQ(g2, 0.0);
  EXPECT_EQ(i2, 0.0);
  // Grain at 7.7, intruder at 6.6: at the centre overlaps 0.2 and 0.1.
  auto [g3, i3] = radial_force(centre, 7.7, 6.6);
  EXPECT_NEAR(g3, -0.2, 1e-12);
  EXPECT_NEAR(i3, -0.1, 1e-12);
  // N counts from R either way.
  EXPECT_EQ(grain_count(centre.system.phi, centre.system.radius, 12, 3),
            grain_count(surface.system.phi, 7.5, 12, 3));
  // The bumpy wall has no centre reading.
  EXPECT_THROW(parse_config("[system]\nphi = 0.6\nwall = \"bumpy\"\nwall_contact = \"centre\"\n"
                            "[drive]\nforce = 0\n[run]\nsteps = 1\n", "t"),
               ConfigError);
}

}  // namespace
}  // namespace gd
