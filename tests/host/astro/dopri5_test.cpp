// The own Dormand–Prince 5(4) against Boost.Odeint's runge_kutta_dopri5 (same tableau: one step agrees
// to rounding; controlled integration agrees within the tolerance) and against Kepler.
#include "srpctl/astro/dopri5.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>
#include <cmath>

#include "srpctl/astro/kepler.hpp"
#include "test_util.hpp"

namespace {

using srpctl::astro::CartesianState;
using srpctl::astro::Dopri5Options;
using srpctl::astro::Dopri5Stats;
using srpctl::astro::integrate_dopri5;
using srpctl::astro::Vector6d;

using srpctl::astro::test::kMu;
using Array6 = std::array<double, 6>;

// Cowell two-body, the test problem for both integrators.
Vector6d two_body(const Vector6d& y) {
  const Eigen::Vector3d r = y.head<3>();
  const double rn = r.norm();
  Vector6d d;
  d << y.tail<3>(), -kMu / (rn * rn * rn) * r;
  return d;
}

void two_body_odeint(const Array6& y, Array6& dydt, double /*t*/) {
  const Vector6d d = two_body(Eigen::Map<const Vector6d>(y.data()));
  Eigen::Map<Vector6d>(dydt.data()) = d;
}

// e = 0.5 ellipse, rp = 7000 km, inclined.
Vector6d initial_state() {
  const double rp = 7.0e6;
  const double vp = std::sqrt(kMu * 1.5 / rp);
  Vector6d y;
  y << rp, 0.0, 0.0, 0.0, vp * std::cos(0.5), vp * std::sin(0.5);
  return y;
}

double period() {
  const double a = 7.0e6 / 0.5;
  return 2.0 * M_PI * std::sqrt(a * a * a / kMu);
}

Vector6d kepler(const Vector6d& y0, double dt) {
  const CartesianState x = srpctl::astro::propagate_kepler(kMu, {y0.head<3>(), y0.tail<3>()}, dt);
  Vector6d y;
  y << x.r_N, x.v_N;
  return y;
}

double pos_rel(const Vector6d& a, const Vector6d& b) { return (a.head<3>() - b.head<3>()).norm() / b.head<3>().norm(); }

}  // namespace

TEST_CASE("dopri5: one step equals Boost.Odeint's runge_kutta_dopri5 step to rounding", "[dopri5]") {
  const Vector6d y0 = initial_state();
  const double h = 60.0;
  Dopri5Options o;
  o.rtol = 1e30;  // accept the single step whatever its error
  o.initial_step = h;
  Dopri5Stats st;
  const Vector6d own = integrate_dopri5([](double, const Vector6d& y) { return two_body(y); }, 0.0, y0, h, o, &st);
  REQUIRE(st.accepted == 1);
  REQUIRE(st.rejected == 0);

  Array6 x{};
  Eigen::Map<Vector6d>(x.data()) = y0;
  boost::numeric::odeint::runge_kutta_dopri5<Array6> stepper;
  stepper.do_step(two_body_odeint, x, 0.0, h);
  const Vector6d boost_y = Eigen::Map<const Vector6d>(x.data());
  // Same tableau, different summation order: agreement to a few ulp of each component.
  for (int i = 0; i < 6; ++i) CHECK(std::abs(own[i] - boost_y[i]) <= 8e-16 * std::max(std::abs(boost_y[i]), 1.0));
  // Both differ from the exact (Kepler) step by the method's local error, far above rounding.
  CHECK(pos_rel(own, kepler(y0, h)) > 1e-14);
}

TEST_CASE("dopri5: controlled integration over an orbit agrees with Boost.Odeint and Kepler", "[dopri5]") {
  const Vector6d y0 = initial_state();
  const double t1 = period();
  const Vector6d exact = kepler(y0, t1);
  for (double tol : {1e-8, 1e-10, 1e-12}) {
    INFO("tol " << tol);
    Dopri5Options o;
    o.rtol = tol;
    o.atol.head<3>().setConstant(tol * 7e6);
    o.atol.tail<3>().setConstant(tol * 7e3);
    Dopri5Stats st;
    const Vector6d own = integrate_dopri5([](double, const Vector6d& y) { return two_body(y); }, 0.0, y0, t1, o, &st);

    Array6 x{};
    Eigen::Map<Vector6d>(x.data()) = y0;
    const auto boost_steps = boost::numeric::odeint::integrate_adaptive(
        boost::numeric::odeint::make_controlled<boost::numeric::odeint::runge_kutta_dopri5<Array6>>(tol, tol),
        two_body_odeint, x, 0.0, t1, 10.0);
    const Vector6d boost_y = Eigen::Map<const Vector6d>(x.data());
    const double e_own = pos_rel(own, exact);
    const double e_boost = pos_rel(boost_y, exact);
    // Global error over the orbit, a modest multiple of the tolerance for both (measured: own 400, 250
    // and 165 × tol at 1e-8, 1e-10, 1e-12 with the RMS norm; odeint's max norm is ~7× tighter per tol).
    CHECK(e_own <= 1000.0 * tol);
    CHECK(e_boost <= 1000.0 * tol);
    CHECK(pos_rel(own, boost_y) <= 1000.0 * tol);
    // Comparable work: the step counts differ only by the error norms (RMS vs max) and controllers.
    CHECK(st.accepted <= 3 * static_cast<int>(boost_steps) + 10);
    WARN("dopri5 tol " << tol << ": own " << st.accepted << " steps (" << st.rejected << " rejected), error " << e_own
                       << "; odeint " << boost_steps << " steps, error " << e_boost);
  }
}

TEST_CASE("dopri5: lands exactly on t1, never evaluates beyond it, and chains over samples", "[dopri5]") {
  const Vector6d y0 = initial_state();
  const double sample = 0.1;
  double t_max = 0.0;
  double t_last = 0.0;
  const srpctl::astro::OdeRhs f = [&](double t, const Vector6d& y) {
    t_max = std::max(t_max, t);
    t_last = t;
    return two_body(y);
  };
  Dopri5Options o;
  o.rtol = 1e-12;
  o.atol.setConstant(1e-9);
  Vector6d y = y0;
  for (int k = 0; k < 2000; ++k) {
    const double t0 = k * sample;
    const double t1 = (k + 1) * sample;
    y = integrate_dopri5(f, t0, y, t1, o);
    REQUIRE(t_max <= t1);
    REQUIRE(t_last == t1);  // the FSAL stage is evaluated at t1 itself
  }
  const Vector6d once = integrate_dopri5(f, 0.0, y0, 200.0, o);
  CHECK(pos_rel(y, kepler(y0, 200.0)) <= 1e-12);
  CHECK(pos_rel(once, kepler(y0, 200.0)) <= 1e-12);
}

TEST_CASE("dopri5: backward integration retraces the forward one", "[dopri5]") {
  const Vector6d y0 = initial_state();
  Dopri5Options o;
  o.rtol = 1e-12;
  o.atol.setConstant(1e-6);
  const auto f = [](double, const Vector6d& y) { return two_body(y); };
  const Vector6d y1 = integrate_dopri5(f, 0.0, y0, 3000.0, o);
  const Vector6d back = integrate_dopri5(f, 3000.0, y1, 0.0, o);
  CHECK(pos_rel(back, y0) <= 1e-10);
}

TEST_CASE("dopri5: per-component atol governs a component that starts at zero", "[dopri5]") {
  // y0' = 1e-3 (exactly linear) and y1' = cos t: only y1 needs steps; a looser atol on y1 means fewer.
  const auto f = [](double t, const Vector6d& y) {
    Vector6d d = Vector6d::Zero();
    d[0] = 1e-3;
    d[1] = std::cos(t) + 0.0 * y[1];
    return d;
  };
  Dopri5Options tight;
  tight.rtol = 1e-12;
  tight.atol.setConstant(1e-12);
  Dopri5Options loose = tight;
  loose.atol[1] = 1e-6;
  Dopri5Stats st_tight;
  Dopri5Stats st_loose;
  const Vector6d a = integrate_dopri5(f, 0.0, Vector6d::Zero(), 20.0, tight, &st_tight);
  const Vector6d b = integrate_dopri5(f, 0.0, Vector6d::Zero(), 20.0, loose, &st_loose);
  CHECK(std::abs(a[1] - std::sin(20.0)) <= 1e-10);
  CHECK(std::abs(b[1] - std::sin(20.0)) <= 1e-4);
  CHECK(st_loose.accepted < st_tight.accepted);
  CHECK(a[0] == Approx(0.02).epsilon(1e-14));
}

TEST_CASE("dopri5: rejects invalid tolerances and non-finite derivatives", "[dopri5]") {
  Dopri5Options o;
  o.rtol = 0.0;
  const auto f = [](double, const Vector6d& y) { return Vector6d(-y); };
  CHECK_THROWS_AS(integrate_dopri5(f, 0.0, Vector6d::Ones(), 1.0, o), srpctl::astro::AstroError);
  o.rtol = 1e-8;
  o.atol[3] = -1.0;
  CHECK_THROWS_AS(integrate_dopri5(f, 0.0, Vector6d::Ones(), 1.0, o), srpctl::astro::AstroError);
  const auto bad = [](double t, const Vector6d& y) { return Vector6d(y / (0.5 - t)); };
  Dopri5Options ok;
  CHECK_THROWS_AS(integrate_dopri5(bad, 0.0, Vector6d::Ones(), 1.0, ok), srpctl::astro::AstroError);
  CHECK(integrate_dopri5(f, 2.0, Vector6d::Ones(), 2.0, ok) == Vector6d::Ones());
}
