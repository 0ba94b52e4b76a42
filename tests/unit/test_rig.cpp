// The rig's LAMMPS-free parts (src/rig): surfaces, the load program, the loading clock,
// the servo, the keyword table, the geometry lay-out, the output names, the restart record,
// the messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "rig/keywords.h"
#include "rig/load_program.h"
#include "rig/messages.h"
#include "rig/surface.h"
#include "rig/wheel_track.h"

using namespace rig;

namespace {

Box box2d(double x0, double x1, double y0, double y1) {
  const double lo[3] = {x0, y0, 0.0}, hi[3] = {x1, y1, 0.0};
  return Box(2, lo, hi);
}

// Random particles in the box [lo, hi] (z = lo[2] if lo[2] == hi[2]): the rig's early-out
// (clear) never skips one that touches an active surface; enough touch and are skipped.
void expect_clear_never_skips(const WheelTrack& r, const double lo[3], const double hi[3], unsigned seed,
                              int min_touching, int min_skipped) {
  int touching = 0, skipped = 0;
  auto uni = [&seed](double a, double b) {
    seed = seed * 1664525u + 1013904223u;
    return a + (b - a) * (seed >> 8) / double(1u << 24);
  };
  for (int n = 0; n < 200000; ++n) {
    const double p[3] = {uni(lo[0], hi[0]), uni(lo[1], hi[1]), lo[2] == hi[2] ? lo[2] : uni(lo[2], hi[2])};
    const double R = uni(0.001, 0.006);
    bool contact = false;
    SurfaceContact sc;
    for (int s = 0; s < NSURF; ++s) contact = contact || (r.active(s) && r.surfaces()[s]->contact(p, R, sc));
    touching += contact;
    if (r.clear(p, R)) {
      ++skipped;
      ASSERT_FALSE(contact) << "confined " << r.settings.confined << " p = " << p[0] << " " << p[1] << " " << p[2]
                            << " R = " << R;
    }
  }
  EXPECT_GT(touching, min_touching);
  EXPECT_GT(skipped, min_skipped);
}

TEST(Surface, BoxFaceCornerAndInside) {
  const Box b = box2d(-1.0, 1.0, 0.0, 0.5);
  SurfaceContact c;
  // above the top face: normal +y, overlap R - distance, contact point on the face
  const double p[3] = {0.3, 0.6, 0.0};
  ASSERT_TRUE(b.contact(p, 0.15, c));
  EXPECT_DOUBLE_EQ(c.n[1], 1.0);
  EXPECT_NEAR(c.overlap, 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(c.point[0], 0.3);
  EXPECT_DOUBLE_EQ(c.point[1], 0.5);
  // beside the corner (1, 0.5): along corner -> centre
  const double q[3] = {1.06, 0.58, 0.0};
  ASSERT_TRUE(b.contact(q, 0.2, c));
  EXPECT_NEAR(c.n[0], 0.6, 1e-12);
  EXPECT_NEAR(c.n[1], 0.8, 1e-12);
  EXPECT_NEAR(c.overlap, 0.1, 1e-12);
  // apart
  const double far[3] = {1.3, 0.9, 0.0};
  EXPECT_FALSE(b.contact(far, 0.2, c));
  EXPECT_TRUE(b.clear_of(far, 0.2));
  EXPECT_FALSE(b.clear_of(q, 0.2));
  // a centre inside leaves through the nearest face (here the top, 0.1 away)
  const double in[3] = {0.0, 0.4, 0.0};
  ASSERT_TRUE(b.contact(in, 0.05, c));
  EXPECT_DOUBLE_EQ(c.n[1], 1.0);
  EXPECT_NEAR(c.overlap, 0.05 + 0.1, 1e-15);
}

TEST(Surface, HalfPlanesAndThreeDimensions) {
  const double lo[3] = {-kInf, -kInf, -kInf}, hi[3] = {0.0, kInf, kInf};
  const Box wall(2, lo, hi);
  SurfaceContact c;
  const double p[3] = {0.01, 123.0, 7.0};
  ASSERT_TRUE(wall.contact(p, 0.02, c));
  EXPECT_DOUBLE_EQ(c.n[0], 1.0);
  EXPECT_NEAR(c.overlap, 0.01, 1e-15);
  // 3D: an edge of a cube, along (1, 1, 0)/sqrt 2
  const double clo[3] = {0.0, 0.0, 0.0}, chi[3] = {1.0, 1.0, 1.0};
  const Box cube(3, clo, chi);
  const double e[3] = {1.1, 1.1, 0.5};
  ASSERT_TRUE(cube.contact(e, 0.2, c));
  EXPECT_NEAR(c.n[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.n[1], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.n[2], 0.0, 1e-15);
  EXPECT_NEAR(c.overlap, 0.2 - 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_THROW(Box(2, chi, clo), std::invalid_argument);
}

// velocity_at(p) = V + Omega x (p - c): a translating, spinning body
TEST(Surface, VelocityOfARigidMotion) {
  Box b = box2d(-1.0, 1.0, -1.0, 1.0);
  const double c[3] = {1.0, 2.0, 0.0}, V[3] = {0.5, -0.25, 0.0}, W[3] = {0.0, 0.0, 3.0};
  b.move_to(c);
  b.set_velocity(V);
  b.set_spin(W);
  const double p[3] = {1.0, 2.5, 0.0};  // 0.5 above the centre: Omega x d = (-1.5, 0, 0)
  double v[3];
  b.velocity_at(p, v);
  EXPECT_DOUBLE_EQ(v[0], 0.5 - 1.5);
  EXPECT_DOUBLE_EQ(v[1], -0.25);
  EXPECT_DOUBLE_EQ(v[2], 0.0);
  // moved: its bounds follow the reference point
  EXPECT_DOUBLE_EQ(b.lo(0), 0.0);
  EXPECT_DOUBLE_EQ(b.hi(1), 3.0);
}

// The rolling wheel's cylinder (issue 19; axis along x, y up, travel along z): tread,
// rim, side, inside, rolling.
TEST(Surface, CylinderTreadRimSideAndInside) {
  const double Rw = 0.1015, hw = 0.025, R = 0.002;
  Cylinder w(Rw, hw);
  const double c0[3] = {0.02, 0.12, 0.05};
  w.move_to(c0);
  SurfaceContact c;
  // under the tread: distance from the axis Rw + R - 1e-4, normal -y, the point on the tread
  const double p1[3] = {0.03, 0.12 - (Rw + R - 1e-4), 0.05};
  ASSERT_TRUE(w.contact(p1, R, c));
  EXPECT_NEAR(c.overlap, 1e-4, 1e-15);
  EXPECT_NEAR(c.n[1], -1.0, 1e-15);
  EXPECT_NEAR(c.point[1], 0.12 - Rw, 1e-15);
  EXPECT_DOUBLE_EQ(c.point[0], 0.03);
  // oblique under the tread, ahead of the wheel: the normal is radial in (y, z)
  const double a = 0.3, rho = Rw + 0.5 * R;
  const double p2[3] = {0.02, 0.12 - rho * std::cos(a), 0.05 + rho * std::sin(a)};
  ASSERT_TRUE(w.contact(p2, R, c));
  EXPECT_NEAR(c.overlap, 0.5 * R, 1e-15);
  EXPECT_NEAR(c.n[2], std::sin(a), 1e-12);
  EXPECT_NEAR(c.n[1], -std::cos(a), 1e-12);
  EXPECT_NEAR(c.n[0], 0.0, 1e-15);
  // beyond the rim (below and beside the end): the nearest point is on the rim circle
  const double p3[3] = {0.02 + hw + 0.001, 0.12 - Rw - 0.001, 0.05};
  ASSERT_TRUE(w.contact(p3, R, c));
  EXPECT_NEAR(c.overlap, R - 0.001 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(c.n[1], -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.n[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.point[0], 0.02 + hw, 1e-15);
  // beside the flat side, radially inside: normal -x
  const double p4[3] = {0.02 - hw - 0.0015, 0.10, 0.06};
  ASSERT_TRUE(w.contact(p4, R, c));
  EXPECT_NEAR(c.overlap, 0.0005, 1e-15);
  EXPECT_DOUBLE_EQ(c.n[0], -1.0);
  // clear of it
  const double p5[3] = {0.02, 0.12 - Rw - R - 1e-9, 0.05};
  EXPECT_FALSE(w.contact(p5, R, c));
  // inside, near the tread: out through the tread; near a side: out through the side
  const double p6[3] = {0.02, 0.12 - Rw + 0.001, 0.05};
  ASSERT_TRUE(w.contact(p6, R, c));
  EXPECT_NEAR(c.overlap, R + 0.001, 1e-15);
  EXPECT_NEAR(c.n[1], -1.0, 1e-15);
  const double p7[3] = {0.02 + hw - 0.001, 0.12 - 0.05, 0.05};
  ASSERT_TRUE(w.contact(p7, R, c));
  EXPECT_NEAR(c.overlap, R + 0.001, 1e-15);
  EXPECT_DOUBLE_EQ(c.n[0], 1.0);
  // at the centre of a wheel narrower than its radius: out through a side
  ASSERT_TRUE(w.contact(c0, R, c));
  EXPECT_DOUBLE_EQ(c.n[0], 1.0);
  EXPECT_NEAR(c.overlap, R + hw, 1e-15);
  // on the axis of one wider than its radius: through the tread, down (-y), where the sample lies
  Cylinder roller(0.01, 0.05);
  roller.move_to(c0);
  ASSERT_TRUE(roller.contact(c0, R, c));
  EXPECT_DOUBLE_EQ(c.n[1], -1.0);
  EXPECT_NEAR(c.overlap, R + 0.01, 1e-15);
  EXPECT_THROW(Cylinder(Rw, 0.0), std::invalid_argument);
  EXPECT_THROW(Cylinder(-1.0, hw), std::invalid_argument);
}

// The contact point's normal and overlap agree with a brute-force nearest point on the
// cylinder's surface, and clear_of() never skips a contact (random spheres about it).
TEST(Surface, CylinderAgreesWithBruteForceAndBounds) {
  const double Rw = 0.1, hw = 0.02;
  Cylinder w(Rw, hw);
  const double c0[3] = {0.1, 0.2, 0.3};
  w.move_to(c0);
  std::uint64_t seed = 12345;
  auto u = [&]() { seed = seed * 6364136223846793005ULL + 1442695040888963407ULL; return (seed >> 11) * 0x1p-53; };
  int contacts = 0, outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const double R = 0.001 + 0.004 * u();
    const double p[3] = {c0[0] + (2 * u() - 1) * (hw + 0.006), c0[1] + (2 * u() - 1) * (Rw + 0.006),
                         c0[2] + (2 * u() - 1) * (Rw + 0.006)};
    SurfaceContact c;
    const bool touch = w.contact(p, R, c);
    if (w.clear_of(p, R)) EXPECT_FALSE(touch) << i;
    const double rho = std::hypot(p[1] - c0[1], p[2] - c0[2]), t = std::fabs(p[0] - c0[0]);
    if (rho <= Rw && t <= hw) continue;  // inside: checked above
    ++outside;
    // brute force: the distance to the solid cylinder in the (rho, t) half-plane
    const double dr = std::max(rho - Rw, 0.0), dt = std::max(t - hw, 0.0), dist = std::hypot(dr, dt);
    EXPECT_EQ(touch, dist < R) << i;
    if (!touch) continue;
    ++contacts;
    EXPECT_NEAR(c.overlap, R - dist, 1e-14) << i;
    // the normal points from the contact point to the centre
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.point[k] + (R - c.overlap) * c.n[k], p[k], 1e-14) << i;
  }
  EXPECT_GT(contacts, 1000);
  EXPECT_GT(outside, 8000);
}

// Rolling without slip: V = (0, 0, v), Omega = (v/Rw, 0, 0); the tread's material at the
// bottom is at rest, at the top it moves at 2v, at the front it moves down at v.
TEST(Surface, CylinderRollsWithoutSlip) {
  const double Rw = 0.1015, v = 0.18;
  Cylinder w(Rw, 0.025);
  const double c0[3] = {0.0, 0.2, 0.0}, V[3] = {0.0, 0.0, v}, W[3] = {v / Rw, 0.0, 0.0};
  w.move_to(c0);
  w.set_velocity(V);
  w.set_spin(W);
  double vb[3], vt[3], vf[3];
  const double bottom[3] = {0.01, 0.2 - Rw, 0.0}, top[3] = {0.0, 0.2 + Rw, 0.0}, front[3] = {0.0, 0.2, Rw};
  w.velocity_at(bottom, vb);
  w.velocity_at(top, vt);
  w.velocity_at(front, vf);
  EXPECT_NEAR(vb[2], 0.0, 1e-15);
  EXPECT_NEAR(vb[1], 0.0, 1e-15);
  EXPECT_NEAR(vt[2], 2.0 * v, 1e-15);
  EXPECT_NEAR(vf[2], v, 1e-15);
  EXPECT_NEAR(vf[1], -v, 1e-15);
}

TEST(LoadProgram, StaticRampAndPasses) {
  LoadSettings s;
  s.load = 700.0, s.ramp = 0.01, s.t_pass = 0.0837;
  const LoadProgram p(s, 1e-5);
  EXPECT_DOUBLE_EQ(p.schedule(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.schedule(0.005), 350.0);
  EXPECT_DOUBLE_EQ(p.schedule(0.02), 700.0);
  EXPECT_FALSE(p.full_load_applied(0.005));
  EXPECT_TRUE(p.full_load_applied(0.01));
  EXPECT_DOUBLE_EQ(p.passes(0.0837 * 3), 3.0);
  EXPECT_DOUBLE_EQ(p.test_time(0.0837 * 53), 60.0);
}

TEST(LoadProgram, CyclicSquareAndHaversinePulses) {
  LoadSettings s;
  s.cyclic = true, s.load = 100.0, s.t_pass = 0.1, s.passes_per_min = 60.0;  // period 1 s
  LoadProgram sq(s, 1e-4);
  EXPECT_DOUBLE_EQ(sq.schedule(0.05), 100.0);
  EXPECT_DOUBLE_EQ(sq.schedule(0.5), 0.0);
  EXPECT_DOUBLE_EQ(sq.schedule(2.05), 100.0);
  EXPECT_DOUBLE_EQ(sq.passes(2.5), 3.0);     // 2 done + the whole loaded part of the third
  EXPECT_DOUBLE_EQ(sq.passes(2.05), 2.5);
  s.haversine = true;
  LoadProgram hv(s, 1e-4);
  EXPECT_NEAR(hv.schedule(1.05), 100.0, 1e-9);  // the peak at mid-pass
  EXPECT_NEAR(hv.schedule(1.025), 50.0, 1e-9);  // sin^2(pi/4)
  EXPECT_FALSE(hv.full_load_applied(1.02));
  EXPECT_TRUE(hv.full_load_applied(1.06));
}

// The full-load event: when the program applies the full load (static: the end of the
// ramp), whatever the wheel's force; then whether the wheel follows: carried at
// (1 - full_tol) of the load, or lagging full/wait after the full load was applied.
TEST(LoadProgram, FullLoadEvent) {
  LoadSettings s;
  s.load = 100.0, s.ramp = 0.01, s.full_tol = 0.01, s.full_wait = 0.01;
  const LoadProgram p(s, 1e-5);
  using F = LoadProgram::Follow;
  EXPECT_FALSE(p.full_load_event(0.005));                          // still ramping
  EXPECT_TRUE(p.full_load_event(0.01));                            // the end of the ramp
  EXPECT_DOUBLE_EQ(p.full_load_time(), 0.01);
  EXPECT_EQ(p.follow(0.012, 98.0, 1.0), F::PENDING);               // 98 % carried
  EXPECT_EQ(p.follow(0.012, 49.6, 0.5), F::CARRIED);               // 99.2 % of P t on the slab
  EXPECT_EQ(p.follow(0.02, 90.0, 1.0), F::LAGGING);                // ramp + full/wait
  s.cyclic = true, s.t_pass = 0.1, s.passes_per_min = 60.0;
  const LoadProgram sq(s, 1e-5);
  EXPECT_TRUE(sq.full_load_event(0.0));                            // a square pulse: at once
  EXPECT_EQ(sq.follow(0.005, 50.0, 1.0), F::PENDING);
  s.haversine = true;
  const LoadProgram hv(s, 1e-5);
  EXPECT_FALSE(hv.full_load_event(0.04));
  EXPECT_TRUE(hv.full_load_event(0.05));                           // the first pass's peak
  EXPECT_EQ(hv.follow(0.05, 0.0, 1.0), F::CARRIED);                // the peak, carried or not
}

// Issue 15, item 3: the full-load event of a wheel that follows the load closely (real
// masses, a short time step) and of one that lags (density scaling, a long time step)
// comes at the same loading time, the end of the ramp, to one time step: it used to wait
// for the wheel's force, at 0.011 s and 0.02 s on the 60 x 25 mm sample.
TEST(WheelTrack, FullLoadEventIndependentOfTheWheelsForce) {
  struct Case {
    double follows, dt;
    bool carried;
  };
  for (const Case& c : {Case{1.0, 1e-6, true}, Case{0.995, 3.3e-6, true}, Case{0.9, 3.1e-5, false},
                        Case{0.5, 7e-6, false}}) {
    WheelTrack w;
    RigGeometry g;
    g.plate_xlo = -0.3, g.plate_xhi = 0.3, g.wall_xlo = -0.1, g.wall_xhi = 0.1, g.gauge_y = 0.02;
    w.set_geometry(g, 0.05);
    const LoadSettings& L = w.settings.load;
    double t_full = -1.0, t_follow = -1.0;
    bool carried = false, lagging = false;
    for (std::int64_t step = 1; step < 100000 && t_follow < 0.0; ++step) {
      w.reactions.s[Reactions::WN] = 1.0, w.reactions.s[Reactions::KC] = 1e6;
      w.reactions.s[Reactions::WFY] = c.follows * w.load_now * w.settings.thickness;
      const StepEvents ev = w.after_contacts(step, c.dt);
      if (ev.full) t_full = w.clock.t;
      if (ev.carried || ev.lagging) t_follow = w.clock.t, carried = ev.carried, lagging = ev.lagging;
    }
    EXPECT_GE(t_full, L.ramp - 1e-9 * c.dt) << c.follows;
    EXPECT_LT(t_full, L.ramp + c.dt) << c.follows;
    EXPECT_EQ(carried, c.carried) << c.follows;
    EXPECT_EQ(lagging, !c.carried) << c.follows;
    if (!c.carried) EXPECT_NEAR(t_follow, L.ramp + L.full_wait, c.dt) << c.follows;
    // the restart record keeps whether the wheel has followed
    WheelTrack b;
    b.unpack(w.pack().data());
    EXPECT_TRUE(b.full && b.followed);
  }
  WheelTrack pending;
  pending.full = true;
  WheelTrack b;
  b.unpack(pending.pack().data());
  EXPECT_TRUE(b.full && !b.followed);
}

TEST(LoadClock, ExactOverManyStepsAndRebased) {
  LoadClock c;
  c.start(100, 1e-5);
  c.advance(100 + 1000000);
  EXPECT_DOUBLE_EQ(c.t, 1000000 * 1e-5);
  c.check(100 + 1000000, 2e-5);  // dt changed at the set-up: rebased
  c.advance(100 + 1000010);
  EXPECT_NEAR(c.t, 10.0 + 10 * 2e-5, 1e-12);
}

TEST(Servo, RemovesAFractionOfTheErrorAndIsCapped) {
  const Servo s{0.1, 0.05};
  const double K = 1e8, dt = 1e-5;  // v = -0.01 m/s, inside the cap
  // a step v dt removes alpha of the error through the stiffness K
  const double v = s.velocity(700.0, 600.0, K, dt, true, true, 700.0);
  EXPECT_NEAR(-v * dt * K, 0.1 * 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.velocity(700.0, 0.0, 1.0, dt, true, true, 700.0), -0.05);
  EXPECT_DOUBLE_EQ(s.velocity(0.0, 0.0, 0.0, dt, false, false, 0.0), -0.05);  // approaching
  EXPECT_DOUBLE_EQ(s.velocity(0.0, 0.0, 0.0, dt, false, true, 0.0), 0.0);     // load off: stays
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> w;
  std::string cur;
  for (char ch : s + " ") {
    if (ch == ' ') {
      if (!cur.empty()) w.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return w;
}

std::string parse_error(const std::string& args, int dim = 2, RigSettings* out = nullptr) {
  RigSettings s;
  s.dim = dim;
  const Keywords k = wheel_track_keywords(s);
  try {
    k.parse(words(args), 0);
    check(s, k);
  } catch (KeywordError& e) {
    return e.what();
  }
  if (out) *out = s;
  return "";
}

TEST(Keywords, TheWheelTrackTable) {
  RigSettings s;
  const Keywords k = wheel_track_keywords(s);
  k.parse(words("mode confined load 350 ramp 0.02 sample NULL 0.03 0.02 loading cyclic pulse haversine "
                "servo 0.2 0.1 control fixed walls -0.01 NULL thickness 0.5"),
          0);
  check(s, k);
  EXPECT_TRUE(s.confined);
  EXPECT_DOUBLE_EQ(s.load.load, 350.0);
  EXPECT_DOUBLE_EQ(s.load.ramp, 0.02);
  EXPECT_FALSE(s.sample[0].set);
  EXPECT_TRUE(s.sample[1].set);
  EXPECT_DOUBLE_EQ(s.sample[2].value, 0.02);
  EXPECT_TRUE(s.load.cyclic && s.load.haversine);
  EXPECT_DOUBLE_EQ(s.servo.alpha, 0.2);
  EXPECT_FALSE(s.servo_control);
  EXPECT_TRUE(s.walls[0].set && !s.walls[1].set);
  EXPECT_TRUE(s.user_thickness);
  EXPECT_TRUE(s.any_geometry());
  EXPECT_TRUE(k.has("wheel/width"));
  EXPECT_TRUE(k.has("wheel/radius"));
}

TEST(Keywords, ErrorsSayWhatIsWrong) {
  EXPECT_EQ(parse_error("load"), "Illegal fix wheel/track command: keyword 'load' needs 1 value(s)");
  EXPECT_EQ(parse_error("load 0"), "Fix wheel/track: load = 0 must be > 0 (force per unit thickness, N/m)");
  EXPECT_EQ(parse_error("mode semi"), "Fix wheel/track: mode must be confined or unconfined, not 'semi'");
  EXPECT_EQ(parse_error("servo 2 0.05"), "Fix wheel/track: servo alpha = 2 must be in (0,1]");
  EXPECT_EQ(parse_error("load 7x"), "Fix wheel/track: load: '7x' is not a number");
  EXPECT_EQ(parse_error("pulse haversine"),
            "Fix wheel/track: pulse haversine needs loading cyclic (a static load has no pulses)");
  EXPECT_NE(parse_error("loading cyclic pass 2").find("pass = 2 s must be shorter than the pass period"),
            std::string::npos);
  const std::string unknown = parse_error("wheel/diameter 0.2");
  EXPECT_EQ(unknown.rfind("Illegal fix wheel/track keyword 'wheel/diameter' (keywords: mode sample", 0), 0u);
  EXPECT_EQ(parse_error("mode confined"), "");
  // the 3D rig's keywords in 2D
  EXPECT_EQ(parse_error("wheel/radius 0.1").rfind("Fix wheel/track: wheel/radius is a keyword of the 3D rig", 0), 0u);
  EXPECT_EQ(parse_error("travel 0.04").rfind("Fix wheel/track: travel is a keyword of the 3D rig", 0), 0u);
}

std::string parse_error_3d(const std::string& args, RigSettings* out = nullptr) { return parse_error(args, 3, out); }

// The 3D rig's keywords: a pressure by default (the program's load is that pressure),
// or a force; the 2D rig's rectangle, slab and pulses refused.
TEST(Keywords, TheThreeDimensionalRig) {
  RigSettings s;
  EXPECT_EQ(parse_error_3d("mode unconfined travel 0.04 wheel/radius 0.1 wheel/width 0.02", &s), "");
  EXPECT_DOUBLE_EQ(s.pressure, 14000.0);
  EXPECT_DOUBLE_EQ(s.load.load, 14000.0);
  EXPECT_DOUBLE_EQ(s.wheel_r, 0.1);
  EXPECT_TRUE(s.travel.set);
  EXPECT_EQ(parse_error_3d("load 700", &s), "");
  EXPECT_DOUBLE_EQ(s.pressure, 0.0);
  EXPECT_DOUBLE_EQ(s.load.load, 700.0);
  EXPECT_EQ(parse_error_3d("load 0"),
            "Fix wheel/track: load = 0 must be > 0 (the wheel's force, N; with section yes per unit thickness, N/m)");
  EXPECT_EQ(parse_error_3d("load 700 pressure 14000").rfind("Fix wheel/track: give either load", 0), 0u);
  EXPECT_EQ(parse_error_3d("wheel/height 0.05").rfind("Fix wheel/track: wheel/height is the 2D rig's", 0), 0u);
  EXPECT_EQ(parse_error_3d("thickness 0.05").rfind("Fix wheel/track: thickness is the 2D rig's slab", 0), 0u);
  EXPECT_EQ(parse_error_3d("loading cyclic").rfind("Fix wheel/track: loading cyclic is the 2D rig's", 0), 0u);
  EXPECT_EQ(parse_error_3d("travel -1"), "Fix wheel/track: travel = -1 must be >= 0");
}

// section yes: the 2D rig (boxes, a load per unit thickness) on a 3D slice; refused in
// 2D, with thickness (the slice's is the box's), and with the rolling wheel's keywords.
TEST(Keywords, TheSectionOnASlice) {
  RigSettings s;
  EXPECT_EQ(parse_error_3d("mode confined load 700 section yes", &s), "");
  EXPECT_TRUE(s.section);
  EXPECT_EQ(s.dim, 2);  // the rig's geometry: the 2D section's
  EXPECT_DOUBLE_EQ(s.load.load, 700.0);
  EXPECT_DOUBLE_EQ(s.pressure, 14000.0);  // unused: the 2D rig has no patch
  EXPECT_EQ(surface_count(s.dim), static_cast<int>(NSURF_2D));
  EXPECT_EQ(parse_error_3d("section no", &s), "");
  EXPECT_EQ(s.dim, 3);
  EXPECT_EQ(parse_error_3d("section yes thickness 0.03").rfind("Fix wheel/track: thickness: with section yes", 0), 0u);
  EXPECT_EQ(parse_error_3d("section yes wheel/radius 0.1").rfind("Fix wheel/track: wheel/radius is a keyword of the 3D rig", 0), 0u);
  EXPECT_EQ(parse_error_3d("section yes travel 0.1").rfind("Fix wheel/track: travel is a keyword of the 3D rig", 0), 0u);
  EXPECT_EQ(parse_error_3d("load 0 section yes"),
            "Fix wheel/track: load = 0 must be > 0 (the wheel's force, N; with section yes per unit thickness, N/m)");
  EXPECT_EQ(parse_error("section yes").rfind("Fix wheel/track: section yes puts the 2D rig on a 3D slice", 0), 0u);
  EXPECT_EQ(parse_error("section maybe"), "Fix wheel/track: section must be no or yes, not 'maybe'");
}

RigGeometry layout_3d(WheelTrack& r, double wheel_bottom) {
  const SampleExtent e{0.0, 0.04, 0.025, 0.0, 0.0, 0.06};
  const RigGeometry g = lay_out(r.settings, e);
  r.set_geometry(g, wheel_bottom);
  return g;
}

// 3D lay-out: the end walls at the sample's ends, the stroke about the middle; the wheel
// rolls from the low end once the load is full, passes the middle twice per cycle, and
// the device's rut depth is the wheel's drop between its passes over the middle.
TEST(WheelTrack, ThreeDimensionalStrokeAndMiddleStation) {
  RigSettings st;
  st.dim = 3;
  st.wheel_w = 0.02;
  st.travel = {true, 0.04};
  st.load.ramp = 0.0;
  st.load.load = st.pressure;
  WheelTrack r(st);
  const RigGeometry g = layout_3d(r, 0.026);
  EXPECT_DOUBLE_EQ(g.wheel_zmid, 0.03);
  EXPECT_DOUBLE_EQ(g.travel, 0.04);
  EXPECT_DOUBLE_EQ(r.wheel_z, 0.01);  // the low end: the load is ramped up there
  EXPECT_DOUBLE_EQ(r.axis_y(), 0.026 + 0.1015);
  // the stroke: -A cos(2 pi f t), f = 53 / 120 Hz
  const double f = 53.0 / 120.0, A = 0.02, dt = 1e-4;
  r.full = true, r.t_full = 0.5;
  double z, vz;
  r.stroke(0.5 + 0.25 / f, z, vz);
  EXPECT_NEAR(z, 0.03, 1e-15);
  EXPECT_NEAR(vz, A * 2 * M_PI * f, 1e-12);
  r.stroke(0.5 + 0.5 / f, z, vz);
  EXPECT_NEAR(z, 0.05, 1e-15);
  EXPECT_NEAR(vz, 0.0, 1e-12);
  // step through two cycles with the wheel sinking: four passes over the middle
  r.full = false;
  r.clock.start(0, dt);
  r.reactions = Reactions();
  r.after_contacts(0, dt);  // the event at t = 0 (no ramp)
  EXPECT_TRUE(r.full);
  const int steps = (int) std::ceil(2.0 / f / dt);
  for (int n = 1; n <= steps; ++n) {
    r.move_wheel(dt);
    r.wheel_y = 0.026 - 1e-6 * n;  // a sinking wheel (the servo is tested in 2D)
    r.after_contacts(n, dt);
  }
  const double none[NMEASURED] = {};
  EXPECT_EQ(r.output(MID_PASSES, none), 4.0);
  EXPECT_NEAR(r.output(PASSES, none), 4.0, 2 * 2 * f * dt);
  EXPECT_NEAR(r.output(RUT_MID, none), 1e-6 * (steps * 7.0 / 8.0 - steps / 8.0), 2e-6);
  // rolling without slip: the spin of the wheel surface
  EXPECT_DOUBLE_EQ(r.output(WHEEL_OMEGA, none), r.wheel_vz / 0.1015);
  EXPECT_DOUBLE_EQ(r.surfaces()[WHEEL]->spin()[0], r.wheel_vz / 0.1015);
  EXPECT_DOUBLE_EQ(r.surfaces()[WHEEL]->velocity()[2], r.wheel_vz);
  // a stroke longer than the sample is refused
  st.travel = {true, 0.06};
  WheelTrack bad(st);
  EXPECT_THROW(layout_3d(bad, 0.026), KeywordError);
}

// 3D: the early-out never skips a sphere that touches an active surface (the cylinder,
// the plate, the side walls when confined, the end walls), and skips the interior ones.
TEST(WheelTrack, ThreeDimensionalClearNeverSkipsAContact) {
  for (bool confined : {true, false}) {
    RigSettings st;
    st.dim = 3;
    st.confined = confined;
    st.wheel_w = 0.02;
    st.travel = {true, 0.04};
    WheelTrack r(st);
    layout_3d(r, 0.026);
    EXPECT_EQ(r.nsurf(), 6);
    EXPECT_EQ(r.active(LEFT), confined);
    EXPECT_TRUE(r.active(END_LO) && r.active(END_HI));
    const double mid[3] = {0.02, 0.012, 0.03};
    EXPECT_TRUE(r.clear(mid, 0.002));
    const double lo[3] = {-0.005, -0.005, -0.005}, hi[3] = {0.045, 0.035, 0.065};
    expect_clear_never_skips(r, lo, hi, 4321u, 10000, 20000);
  }
}

// 3D: the wheel's start height clears a sphere under its rim exactly.
TEST(Geometry, ThreeDimensionalWheelClearance) {
  const double rw = 0.1015, wx0 = 0.01, wx1 = 0.03, wz = 0.02;
  const double spheres[2][3] = {{0.0305, 0.004, 0.021}, {0.02, 0.004, 0.0235}};  // beside the rim; under the tread
  for (const auto& q : spheres) {
    const double p[3] = {q[0], q[1], q[2]}, R = 0.0015;
    const double bottom = wheel_clearance_3d(p, R, wx0, wx1, rw, wz);
    Cylinder c(rw, 0.5 * (wx1 - wx0));
    SurfaceContact sc;
    const double at[3] = {0.02, bottom + rw, wz}, below[3] = {0.02, bottom + rw - 1e-9, wz};
    c.move_to(at);
    EXPECT_FALSE(c.contact(p, R, sc));
    c.move_to(below);
    EXPECT_TRUE(c.contact(p, R, sc));
  }
  const double far[3] = {0.05, 0.004, 0.02};
  EXPECT_EQ(wheel_clearance_3d(far, 0.0015, wx0, wx1, rw, wz), -kInf);
}

// 3D restart: the 2D record and the stroke's state; the outputs come back the same.
TEST(WheelTrack, ThreeDimensionalRestartRoundTrip) {
  RigSettings st;
  st.dim = 3;
  st.wheel_w = 0.02;
  st.travel = {true, 0.04};
  WheelTrack a(st);
  layout_3d(a, 0.026);
  a.clock.start(0, 1e-4);
  a.clock.advance(5000);
  a.full = true, a.t_full = 0.1, a.mid_passes = 3, a.y_mid_first = 0.0259, a.y_mid_last = 0.0255;
  a.move_wheel(1e-4);
  double ref[NMEASURED];
  for (int k = 0; k < NMEASURED; k++) ref[k] = 0.001 * k;
  a.set_outline_reference(ref);
  const std::vector<double> rec = a.pack();
  EXPECT_EQ(rec.size(), 61u);  // 41, then the outline profile's reference (2D only; kept alike)
  {
    std::vector<double> v4(rec.begin(), rec.begin() + 41);
    v4[0] = 3.0, v4[1] = 41.0;
    WheelTrack w(st);
    EXPECT_TRUE(w.unpack(v4.data()));  // the free wheel's build, before the profile
    EXPECT_DOUBLE_EQ(w.spin(), a.spin());
  }
  WheelTrack b(st);
  EXPECT_TRUE(b.unpack(rec.data()));
  EXPECT_EQ(b.pack(), rec);
  // the spin and the angle of the rolling wheel: a run resumed with a free wheel goes on with them
  EXPECT_DOUBLE_EQ(b.wheel_omega, a.spin());
  EXPECT_DOUBLE_EQ(b.wheel_angle, a.angle());
  EXPECT_GT(std::fabs(a.spin()), 0.0);
  RigSettings freed = st;
  freed.free_spin = true, freed.wheel_inertia = 0.01;
  WheelTrack f(freed);
  EXPECT_TRUE(f.unpack(rec.data()));
  EXPECT_DOUBLE_EQ(f.spin(), a.spin());
  EXPECT_DOUBLE_EQ(f.angle(), a.angle());
  // a record of the builds before the free wheel (39 values): read as the rolling wheel's
  std::vector<double> old(rec.begin(), rec.begin() + 39);
  old[0] = 3.0, old[1] = 39.0;
  WheelTrack o(freed);
  EXPECT_TRUE(o.unpack(old.data()));
  EXPECT_DOUBLE_EQ(o.spin(), a.spin());
  EXPECT_NEAR(o.angle(), a.angle(), 1e-12);
  const double none[NMEASURED] = {};
  for (int n = 0; n < NOUT; n++) EXPECT_DOUBLE_EQ(b.output(n, none), a.output(n, none)) << output_names()[n].name;
  EXPECT_NEAR(b.output(RUT_MID, none), 0.0004, 1e-15);
  // a 2D record in a 3D rig (and back) is refused
  WheelTrack two;
  EXPECT_THROW(two.unpack(rec.data()), KeywordError);
  // another stroke rate after the event would make the wheel jump: refused
  RigSettings other = st;
  other.load.passes_per_min = 60.0;
  WheelTrack c(other);
  try {
    c.unpack(rec.data());
    ADD_FAILURE() << "a changed passes/min was accepted";
  } catch (KeywordError& e) {
    EXPECT_NE(std::string(e.what()).find("passes/min = 60 differs from the restart file's 53"), std::string::npos)
        << e.what();
  }
}

// The free wheel (wheel/spin free): I dw/dt = the contacts' torque about the axle, the
// wheel's tread then moving at V + Omega x (p - c) with its own spin; the spin update
// refused when dt^2 K / I > 1; its keywords refused in 2D and without each other.
TEST(WheelTrack, FreeWheelSpinsUnderTheContactsTorque) {
  RigSettings st;
  st.dim = 3;
  st.wheel_w = 0.02;
  st.travel = {true, 0.04};
  st.free_spin = true;
  st.wheel_inertia = 0.5;
  WheelTrack r(st);
  layout_3d(r, 0.026);
  // one contact at the wheel's bottom: +z on the particle, so -z on the wheel's bottom;
  // about x that is arm_y (-f_z) = (-R)(-2) = +2R, a spin whose bottom moves to -z
  const double f[3] = {0.0, 0.0, 2.0}, arm[3] = {0.0, -st.wheel_r, 0.0};
  const double dt = 1e-3;
  double* sums = r.reactions.s;
  for (int k = 0; k < Reactions::COUNT; ++k) sums[k] = 0.0;
  tally_reaction(WHEEL, f, 1000.0, sums, arm);
  EXPECT_DOUBLE_EQ(sums[Reactions::WTX], st.wheel_r * 2.0);
  EXPECT_DOUBLE_EQ(sums[Reactions::WKR], 1000.0 * st.wheel_r * st.wheel_r);
  const double none[NMEASURED] = {};
  for (int n = 1; n <= 10; ++n) {
    const StepEvents ev = r.after_contacts(n, dt);
    EXPECT_FALSE(ev.spin_unstable);
    EXPECT_NEAR(r.spin(), n * dt * (st.wheel_r * 2.0) / st.wheel_inertia, 1e-15);
  }
  EXPECT_DOUBLE_EQ(r.output(WHEEL_OMEGA, none), r.spin());
  EXPECT_DOUBLE_EQ(r.output(WHEEL_TORQUE, none), st.wheel_r * 2.0);
  // the angle: the sum of the steps' spins times dt
  const double w0 = r.spin(), a0 = r.angle();
  // the tread's velocity at the bottom: v_z - omega R (the wheel has not moved along z)
  r.move_wheel(dt);
  EXPECT_DOUBLE_EQ(r.angle(), a0 + dt * w0);
  EXPECT_DOUBLE_EQ(r.output(WHEEL_ANGLE, none), r.angle());
  double v[3];
  const double* c = r.surfaces()[WHEEL]->centre();
  const double bottom[3] = {c[0], c[1] - st.wheel_r, c[2]};
  r.surfaces()[WHEEL]->velocity_at(bottom, v);
  EXPECT_NEAR(v[2], r.wheel_vz - r.spin() * st.wheel_r, 1e-15);
  EXPECT_LT(v[2], 0.0);  // its bottom dragged along the push on it, -z
  // stiff contacts for this inertia and step: dt^2 K / I > 1 is refused
  sums[Reactions::WKR] = 1.01 * st.wheel_inertia / (dt * dt);
  EXPECT_TRUE(r.after_contacts(11, dt).spin_unstable);
  // rolling without slip: omega = v_z / R, whatever the torque
  RigSettings roll = st;
  roll.free_spin = false;
  roll.wheel_inertia = 0.0;
  WheelTrack w(roll);
  layout_3d(w, 0.026);
  w.wheel_vz = 0.05;
  for (int k = 0; k < Reactions::COUNT; ++k) w.reactions.s[k] = 0.0;
  w.reactions.s[Reactions::WTX] = 5.0;
  w.after_contacts(1, dt);
  EXPECT_DOUBLE_EQ(w.spin(), 0.05 / st.wheel_r);
  // rolling: the angle is the distance from the stroke's start over R
  w.wheel_z += 0.003;
  EXPECT_NEAR(w.angle(), 0.003 / st.wheel_r, 1e-12);
}

TEST(Keywords, TheFreeWheel) {
  RigSettings s;
  EXPECT_EQ(parse_error_3d("wheel/spin free wheel/inertia 0.01", &s), "");
  EXPECT_TRUE(s.free_spin);
  EXPECT_DOUBLE_EQ(s.wheel_inertia, 0.01);
  EXPECT_EQ(parse_error_3d("wheel/spin roll", &s), "");
  EXPECT_FALSE(s.free_spin);
  EXPECT_EQ(parse_error_3d("wheel/spin free").rfind("Fix wheel/track: wheel/spin free needs wheel/inertia", 0), 0u);
  EXPECT_EQ(parse_error_3d("wheel/inertia 0.01").rfind("Fix wheel/track: wheel/inertia is the free wheel's", 0), 0u);
  EXPECT_EQ(parse_error_3d("wheel/spin free wheel/inertia 0"), "Fix wheel/track: wheel/inertia = 0 must be > 0 (kg m^2)");
  EXPECT_EQ(parse_error_3d("wheel/spin slide"), "Fix wheel/track: wheel/spin must be roll or free, not 'slide'");
  EXPECT_EQ(parse_error("wheel/spin free wheel/inertia 0.01").rfind("Fix wheel/track: wheel/spin is a keyword of the 3D rig", 0), 0u);
}

TEST(Geometry, DefaultsAndErrors) {
  RigSettings s;
  s.confined = true;
  s.wheel_w = 0.05;
  const SampleExtent e{-0.1, 0.1, 0.05, 0.0};
  const RigGeometry g = lay_out(s, e);
  EXPECT_DOUBLE_EQ(g.plate_xlo, -0.3);
  EXPECT_DOUBLE_EQ(g.plate_xhi, 0.3);
  EXPECT_DOUBLE_EQ(g.wall_xlo, -0.1);
  EXPECT_DOUBLE_EQ(g.wall_xhi, 0.1);
  EXPECT_DOUBLE_EQ(g.wheel_x0(), -0.025);
  EXPECT_DOUBLE_EQ(g.gauge_y, 0.025);
  s.wheel_w = 0.3;
  try {
    lay_out(s, e);
    FAIL() << "a wheel wider than the sample";
  } catch (KeywordError& err) {
    EXPECT_NE(std::string(err.what()).find("is wider than the sample (0.2 m"), std::string::npos) << err.what();
  }
  s.wheel_w = 0.05;
  s.plate_w = {true, 0.1};
  EXPECT_THROW(lay_out(s, e), KeywordError);
}

// The wheel's start height clears a disk beside its corner exactly: no contact there,
// a contact just below.
TEST(Geometry, WheelClearanceAgainstTheCorner) {
  const double x = 0.0105, y = 0.003, R = 0.0015, wx0 = -0.01, wx1 = 0.01;
  const double c = wheel_clearance(x, y, R, wx0, wx1);
  EXPECT_NEAR(c, y + std::sqrt(R * R - 0.0005 * 0.0005), 1e-15);
  SurfaceContact sc;
  const double p[3] = {x, y, 0.0};
  EXPECT_FALSE(box2d(wx0, wx1, c, c + 0.05).contact(p, R, sc));
  EXPECT_TRUE(box2d(wx0, wx1, c - 1e-9, c + 0.05).contact(p, R, sc));
  EXPECT_EQ(wheel_clearance(0.02, y, R, wx0, wx1), -kInf);
}

TEST(Outputs, NamesAreUniqueVariableNames) {
  std::set<std::string> seen;
  for (const auto& o : output_names()) {
    const std::string n = o.name;
    EXPECT_TRUE(seen.insert(n).second) << n;
    for (char ch : n) EXPECT_TRUE(std::isalnum((unsigned char) ch) || ch == '_') << n;
    EXPECT_GT(std::string(o.what).size(), 5u) << n;
  }
  EXPECT_EQ(seen.size(), (size_t) NOUT);
  EXPECT_STREQ(output_names()[RUT_FULL].name, "rut");
  EXPECT_STREQ(output_names()[CONFINED].name, "confined");
}

TEST(WheelTrack, RestartRecordRoundTrip) {
  WheelTrack a;
  RigGeometry g;
  g.plate_xlo = -0.3, g.plate_xhi = 0.3, g.wall_xlo = -0.1, g.wall_xhi = 0.1, g.wheel_x = 0.01, g.gauge_y = 0.02;
  a.set_geometry(g, 0.05);
  a.wheel_v = -0.01;
  a.clock.start(10, 1e-5);
  a.clock.advance(510);
  a.full = true, a.y_full = 0.049, a.y_first = 0.0499;
  double ref[NMEASURED];
  for (int k = 0; k < NMEASURED; k++) ref[k] = (k % 2 ? 0.11 : -0.11) + 1e-4 * k;
  a.set_outline_reference(ref);
  const std::vector<double> rec = a.pack();
  WheelTrack b;
  EXPECT_TRUE(b.unpack(rec.data()));
  EXPECT_EQ(b.pack(), rec);
  EXPECT_TRUE(b.profile_restored);
  // a record of the builds before the outline profile (27 values): read, the profile unknown
  std::vector<double> before(rec.begin(), rec.begin() + 27);
  before[0] = 3.0, before[1] = 27.0;
  WheelTrack o;
  EXPECT_TRUE(o.unpack(before.data()));
  EXPECT_FALSE(o.profile_restored);
  EXPECT_DOUBLE_EQ(o.gauge_ref[1], b.gauge_ref[1]);
  // a version-3 record that already holds the profile (47 values: a few builds wrote so)
  std::vector<double> v3 = rec;
  v3[0] = 3.0;
  WheelTrack w3;
  EXPECT_TRUE(w3.unpack(v3.data()));
  EXPECT_TRUE(w3.profile_restored);
  EXPECT_EQ(w3.pack(), rec);
  EXPECT_EQ(o.output(BULGE_LEFT, ref), 0.0);
  const double none[NMEASURED] = {};
  for (int n = 0; n < NOUT; n++) EXPECT_DOUBLE_EQ(b.output(n, none), a.output(n, none)) << output_names()[n].name;
  EXPECT_DOUBLE_EQ(b.output(RUT_FULL, none), 0.049 - 0.05);
  const double newer[2] = {7.0, 27.0}, older[2] = {2.0, 26.0};
  EXPECT_THROW(b.unpack(newer), KeywordError);
  try {
    b.unpack(older);
    ADD_FAILURE() << "a version-2 record was read";
  } catch (KeywordError& e) {
    EXPECT_NE(std::string(e.what()).find("an earlier build"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start again from the data file"), std::string::npos) << e.what();
  }
  std::vector<double> cut = rec;
  cut[1] = 20.0;
  EXPECT_THROW(b.unpack(cut.data()), KeywordError);
}

// The early-out never skips a particle that touches an active surface, and skips the
// interior ones (confined and unconfined).
TEST(WheelTrack, ClearNeverSkipsAContact) {
  for (bool confined : {true, false}) {
    RigSettings st;
    st.confined = confined;
    WheelTrack r(st);
    RigGeometry g;
    g.plate_y = 0.0, g.plate_xlo = -0.12, g.plate_xhi = 0.12, g.wall_xlo = -0.1, g.wall_xhi = 0.1;
    g.wheel_x = 0.0, g.wheel_w = 0.05, g.wheel_h = 0.05;
    r.set_geometry(g, 0.05);
    const double mid[3] = {0.0, 0.025, 0.0};
    EXPECT_TRUE(r.clear(mid, 0.002));
    const double lo[3] = {-0.13, -0.005, 0.0}, hi[3] = {0.13, 0.11, 0.0};
    expect_clear_never_skips(r, lo, hi, 12345u, 1000, 50000);
  }
}

// The adapter's per-rank reductions: only the group's particles, edges and chords exact.
TEST(WheelTrack, LocalReductions) {
  double xy[4][3] = {{0.0, 0.01, 0}, {0.02, 0.03, 0}, {-0.05, 0.0, 0}, {0.04, 0.011, 0}};
  double* x[4] = {xy[0], xy[1], xy[2], xy[3]};
  const double R[4] = {0.001, 0.002, 0.003, 0.0015};
  const int mask[4] = {1, 1, 2, 1};  // the third is not in the group
  const LocalParticles p{4, 2, x, R, mask, 1};
  double lo[6], count;
  local_extent(p, lo, count);
  EXPECT_EQ(count, 3.0);
  EXPECT_DOUBLE_EQ(lo[0], -0.001);            // min(x - R)
  EXPECT_DOUBLE_EQ(-lo[1], 0.0415);           // max(x + R)
  EXPECT_DOUBLE_EQ(-lo[2], 0.032);            // max(y + R)
  EXPECT_DOUBLE_EQ(lo[3], 0.009);             // min(y - R)
  double cover[2];
  local_wheel_cover(p, 0.015, 0.025, cover);  // only the second centre is under it
  EXPECT_EQ(cover[0], 1.0);
  EXPECT_GE(cover[1], 0.032);
  EXPECT_LT(cover[1], 0.032 + 1e-15);
  local_wheel_cover(p, 0.005, 0.0055, cover);  // no centre under it, the first reaches in
  EXPECT_EQ(cover[0], 0.0);
  double out[2 * (OUTLINE_BINS + 1)];
  std::vector<double> chords;
  local_gauge_chords(p, 0.0105, 0.0, chords);  // chords at y = 0.0105: half = sqrt(R^2 - dy^2)
  outline_profile(chords, 0.02, out);          // (the sample's centre between them)
  EXPECT_EQ(chords.size(), 6u);                // the first and the fourth reach that height
  EXPECT_NEAR(out[2 * GAUGE_BIN], 0.0 - std::sqrt(1e-6 - 0.25e-6), 1e-15);
  EXPECT_NEAR(out[2 * GAUGE_BIN + 1], 0.04 + std::sqrt(2.25e-6 - 0.25e-6), 1e-15);
  chords.clear();
  local_gauge_chords(p, 0.1, 0.0, chords);     // nobody at that height
  outline_profile(chords, 0.02, out);
  EXPECT_EQ(out[2 * GAUGE_BIN], kInf);
}

// The outline over the height: each bin sees the particles that reach into it, by the
// chord at the bin's nearest edge; the bulge outputs are the largest and the mean outward
// movement of the bins since the full load, bins empty then or now left out.
TEST(WheelTrack, OutlineOverTheHeight) {
  // bins of 1 mm over [0, 0.01], the sample's centre at x = 0.025: a disk centred in bin
  // 2 (left of the centre), one reaching from bin 6 into 7 (and into 5), one in bin 9; in
  // bin 6 also two disks to its left (a run of three right of the centre), three touching
  // ones left of the centre, and one kicked far away to the left: not the sample's side
  double xy[9][3] = {{0.001, 0.0025, 0}, {0.05, 0.0062, 0},  {0.02, 0.0095, 0},
                     {0.0485, 0.0065, 0}, {0.0470, 0.0065, 0}, {-0.15, 0.0065, 0},
                     {0.0, 0.0065, 0},    {0.0008, 0.0065, 0}, {0.0016, 0.0065, 0}};
  double* x[9];
  for (int k = 0; k < 9; k++) x[k] = xy[k];
  const double R[9] = {0.0004, 0.0009, 0.0003, 0.0004, 0.0004, 0.0004, 0.0004, 0.0004, 0.0004};
  const int mask[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
  const LocalParticles p{9, 2, x, R, mask, 1};
  std::vector<double> chords;
  local_outline_chords(p, 0.0, 0.01, chords);
  EXPECT_EQ(chords.size() % 3, 0u);
  double lo[2 * (OUTLINE_BINS + 1)];
  outline_profile(chords, 0.025, lo);
  EXPECT_NEAR(lo[2 * 2], 0.001 - 0.0004, 1e-15);                // bin 2 holds the first centre
  EXPECT_EQ(lo[2 * 2 + 1], -kInf);                               // and nothing right of the centre
  const double dy = 0.007 - 0.0062;                               // the second reaches bin 7 by 0.1 mm
  EXPECT_NEAR(lo[2 * 7 + 1], 0.05 + std::sqrt(0.0009 * 0.0009 - dy * dy), 1e-15);
  EXPECT_NEAR(lo[2 * 5 + 1], 0.05 + std::sqrt(0.0009 * 0.0009 - 0.0002 * 0.0002), 1e-15);  // and bin 5 from above
  EXPECT_NEAR(lo[2 * 6], 0.0 - 0.0004, 1e-15);                     // the left run of three; the far one left out
  EXPECT_NEAR(lo[2 * 6 + 1], 0.05 + 0.0009, 1e-15);                // the right run of three
  EXPECT_EQ(lo[2 * 4], kInf);                                      // nobody in bins 0, 1, 4, 8
  EXPECT_EQ(lo[2 * 4 + 1], -kInf);
  EXPECT_EQ(lo[0], kInf);
  EXPECT_EQ(lo[2 * 8], kInf);
  EXPECT_NEAR(lo[2 * 9], 0.02 - 0.0003, 1e-15);
  // bin 9's one disk is left of the centre: it gives the left edge only
  EXPECT_EQ(lo[2 * 9 + 1], -kInf);
  // a crack splits a band into two long runs: both are the sample (their outer ends); a
  // lone chord far out is not
  {
    std::vector<double> c2;
    for (int m = 0; m < 4; m++) c2.insert(c2.end(), {3.0, 0.001 * m, 0.001 * m + 0.0012});      // 0 .. 4.2 mm
    for (int m = 0; m < 4; m++) c2.insert(c2.end(), {3.0, 0.02 + 0.001 * m, 0.0212 + 0.001 * m});  // 20 .. 24.2 mm
    c2.insert(c2.end(), {3.0, 0.3, 0.3005});
    double o2[2 * (OUTLINE_BINS + 1)];
    c2.insert(c2.end(), {3.0, -0.3, -0.2995});
    outline_profile(c2, 0.012, o2);
    EXPECT_DOUBLE_EQ(o2[2 * 3], 0.0);
    EXPECT_DOUBLE_EQ(o2[2 * 3 + 1], 0.0242);
  }
  // three ranks, each with every third chord (interleaved): their runs with the widest
  // chord of all, merged, give the same outlines as all the chords on one rank (the adapter)
  {
    std::vector<double> part[3];
    for (std::size_t m = 0; m < chords.size(); m += 3)
      part[(m / 3) % 3].insert(part[(m / 3) % 3].end(), chords.begin() + m, chords.begin() + m + 3);
    double gap = 0.0;
    for (auto& q : part) gap = std::max(gap, widest_chord(q));
    EXPECT_EQ(gap, widest_chord(chords));
    std::vector<double> runs;
    for (auto& q : part) local_outline_runs(q, 0.025, gap, runs);
    double lo2[2 * (OUTLINE_BINS + 1)];
    outline_from_runs(runs, gap, lo2);
    for (int k = 0; k < 2 * (OUTLINE_BINS + 1); k++) EXPECT_EQ(lo2[k], lo[k]) << k;
  }

  WheelTrack r;
  RigGeometry g;
  g.plate_xlo = -0.3, g.plate_xhi = 0.3, g.gauge_y = 0.005;
  r.set_geometry(g, 0.01);
  double ref[NMEASURED], now[NMEASURED];
  for (int k = 0; k < NMEASURED; k++) ref[k] = now[k] = kInf;
  ref[2 + 2 * 3] = -0.1, ref[2 + 2 * 4] = -0.1, ref[2 + 2 * 5] = -0.1;  // left edges of bins 3-5
  ref[2 + 2 * 3 + 1] = 0.1;                                           // a right edge of bin 3
  r.set_outline_reference(ref);
  now[2 + 2 * 3] = -0.101, now[2 + 2 * 4] = -0.104, now[2 + 2 * 6] = -0.2;  // bin 5 emptied, 6 new
  now[2 + 2 * 3 + 1] = 0.0995;                                             // the right side moved in
  EXPECT_EQ(r.output(BULGE_LEFT, now), 0.0);  // before the full load: 0
  r.full = true;
  EXPECT_NEAR(r.output(BULGE_LEFT, now), 0.004, 1e-15);
  EXPECT_NEAR(r.output(BULGE_MEAN_LEFT, now), 0.0025, 1e-15);
  EXPECT_NEAR(r.output(BULGE_RIGHT, now), -0.0005, 1e-15);
  EXPECT_NEAR(r.output(BULGE_MEAN_RIGHT, now), -0.0005, 1e-15);
}

}  // namespace

// ---- what the fix says (src/rig/messages) ----

namespace {

TEST(Messages, StartOverlapsAndWallLaws) {
  RigSettings s;
  RigGeometry g;
  g.plate_y = 0.0005, g.wall_xlo = -0.03, g.wall_xhi = 0.029;
  double worst[NSURF] = {0.01, 0.0, 0.0, 0.0};
  EXPECT_EQ(start_overlap_error(worst, s, g, 0.01, 0.01), "");  // within overlap/tol 0.05
  worst[RIGHT] = 0.666;
  EXPECT_EQ(start_overlap_error(worst, s, g, 0.01, 0.01),
            "Fix wheel/track: the right wall (at x = 0.029) overlaps particles by up to 0.666 radii at the start "
            "(more than overlap/tol = 0.05): move it or settle the sample first");
  worst[WHEEL] = 0.7;  // the wheel is reported first
  EXPECT_EQ(start_overlap_error(worst, s, g, 0.003, 0.0044).rfind("Fix wheel/track: the wheel is not above", 0), 0u);
  const vepd::LinearParams a{0.4e6, 2.4, 0.2}, b{0.5e6, 2.4, 0.2};
  EXPECT_EQ(wall_law_disagreement(1, "aggregate", a, "f.vepd", "aggregate", a, "p.vepd"), "");
  EXPECT_NE(wall_law_disagreement(1, "aggregate", a, "f.vepd", "aggregate", b, "p.vepd"), "");
  EXPECT_NE(wall_law_disagreement(2, "mastic", a, "f.vepd", "aggregate", a, "p.vepd").find("atom type 2"),
            std::string::npos);
}

TEST(Messages, RestartAndFullLoad) {
  RigSettings cmd;
  RigGeometry file;
  EXPECT_EQ(restart_geometry_warning(cmd, file), "");  // no geometry keyword given
  cmd.wheel_w = 0.04, cmd.user_wheel_w = true;
  const std::string w = restart_geometry_warning(cmd, file);
  EXPECT_NE(w.find("the wheel is 0.05 m wide and 0.05 m high, not 0.04 and 0.05"), std::string::npos) << w;
  WheelTrack r;
  r.reactions.s[Reactions::WFY] = 693.0;
  r.clock.t = 0.0123;
  EXPECT_EQ(full_load_message(r, 1234),
            "fix wheel/track: full load: the wheel carries 693 N/m of the load 700 N/m at step 1234 (loading time "
            "0.0123 s): the full load is applied, the reference of outputs rut, gauge_left, gauge_right, bulge_*\n");
  EXPECT_EQ(follow_message(r, true, 1234, 4e-6).rfind("fix wheel/track: the wheel carries 693 N/m", 0), 0u);
  const std::string lag = follow_message(r, false, 1234, 4e-6);
  EXPECT_NE(lag.find("below (1 - full/tol) = 0.99 of it"), std::string::npos) << lag;
  EXPECT_NE(lag.find("taken when the full load was applied, at loading time 0.01 s"), std::string::npos) << lag;
  EXPECT_EQ(inside_error(7, WHEEL, 1.25, 99).rfind("Fix wheel/track: particle 7 has passed through the wheel", 0), 0u);
}

}  // namespace
