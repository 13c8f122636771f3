#include "srpctl/analysis/margins.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>

#include "complex_solve.hpp"
#include "srpctl/control/errors.hpp"

namespace srpctl::analysis {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Root of f between lo and hi, where f changes sign, to 1e-12 relative in w. A sign change across a pole
// of the loop (f infinite there; an undamped mode flips the phase) is no root: nullopt.
std::optional<double> bisect(const std::function<double(double)>& f, double lo, double hi) {
  try {
    double f_lo = f(lo);
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      const double f_mid = f(mid);
      if ((f_mid < 0.0) == (f_lo < 0.0)) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
  } catch (const control::InvalidInputError&) {
    return std::nullopt;  // landed on the pole
  }
  return 0.5 * (lo + hi);
}

// Maximum of f on [lo, hi] by golden section (f unimodal there: the grid bracketed the peak).
double golden_max(const std::function<double(double)>& f, double lo, double hi, double* w_at_max) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 200 && b - a > 1e-12 * b; ++i) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  *w_at_max = fc > fd ? c : d;
  return std::max(fc, fd);
}

// The m x m matrices of one point (L, S, the channel loops' systems) on the stack for up to four inputs
// (the firmware's most, norm_limit.hpp), on the heap beyond: they are formed thousands of times a design.
using SmallSquare = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 4, 4>;

// Calls f with L as a SmallSquare when it fits, else as a MatrixXcd: one template body for both.
template <typename F>
auto with_square(const MatrixXcd& L, F&& f) {
  if (L.rows() <= 4 && L.cols() <= 4) return f(SmallSquare(L));
  return f(L);
}

// sigma_max(M). For 2 x 2 from the Hermitian H = M^H M = [a c; conj(c) b] in closed form,
//   sigma_max^2 = (a + b)/2 + sqrt(((a - b)/2)^2 + |c|^2),
// accurate to a few eps relative: the root's argument is a sum of squares, and its rounding is relative
// to a + b (the form (t + sqrt(t^2 - 4 det))/2 lost half the digits when both singular values are close,
// as for two identical channels). Larger sizes by a Jacobi SVD.
template <typename Square>
double max_singular_value(const Square& M) {
  if (M.rows() == 1 && M.cols() == 1) return std::abs(M(0, 0));
  if (M.rows() == 2 && M.cols() == 2) {
    const double a = std::norm(M(0, 0)) + std::norm(M(1, 0));
    const double b = std::norm(M(0, 1)) + std::norm(M(1, 1));
    const std::complex<double> c = std::conj(M(0, 0)) * M(0, 1) + std::conj(M(1, 0)) * M(1, 1);
    const double h = 0.5 * (a - b);
    return std::sqrt(0.5 * (a + b) + std::sqrt(h * h + std::norm(c)));
  }
  return Eigen::JacobiSVD<Square>(M).singularValues()(0);
}

template <typename Square>
Square sensitivity(const Square& L) {
  Square M = Square::Identity(L.rows(), L.cols()) + L;
  Square S = Square::Identity(L.rows(), L.cols());
  if (!detail::solve_in_place(M, S, 0.0)) S.setConstant(std::numeric_limits<double>::infinity());
  return S;
}

// Continuous equivalents |s| [rad/s] of the eigenvalues of M (a loop's open- or closed-loop matrix).
void append_pole_frequencies(const StateSpace& loop, const MatrixXd& M, std::vector<double>* out) {
  if (M.rows() == 0) return;
  const Eigen::VectorXcd eig = M.eigenvalues();
  for (Index i = 0; i < eig.size(); ++i) {
    if (loop.discrete()) {
      if (std::abs(eig(i)) == 0.0) continue;
      out->push_back(std::abs(std::log(eig(i))) / loop.sample_time_s);
    } else {
      out->push_back(std::abs(eig(i)));
    }
  }
}

}  // namespace

std::vector<double> FrequencyGrid::points() const {
  if (!(w_min_rad_s > 0.0) || !(w_max_rad_s > w_min_rad_s) || points_per_decade < 2)
    throw control::InvalidInputError("analysis: a frequency grid needs 0 < w_min < w_max and >= 2 points per decade");
  const double decades = std::log10(w_max_rad_s / w_min_rad_s);
  const int n = std::max(2, static_cast<int>(std::ceil(decades * points_per_decade)) + 1);
  std::vector<double> w(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) w[static_cast<std::size_t>(i)] = w_min_rad_s * std::pow(10.0, decades * i / (n - 1));
  w.back() = w_max_rad_s;
  return w;
}

FrequencyGrid default_grid(const StateSpace& loop) {
  validate(loop);
  std::vector<double> f;
  append_pole_frequencies(loop, loop.A, &f);
  append_pole_frequencies(loop, closed_loop_matrix(loop), &f);
  double fastest = 0.0;
  for (double x : f) fastest = std::max(fastest, x);
  double slowest = kInf;
  for (double x : f)
    if (x > 1e-7 * fastest) slowest = std::min(slowest, x);  // below: an integrator, up to rounding
  if (!(fastest > 0.0)) slowest = fastest = 1.0;
  // Half a grid step off the slowest pole, so that no grid point falls a whole number of decades from it.
  constexpr int kPointsPerDecade = 200;
  FrequencyGrid grid{0.1 * slowest * std::pow(10.0, 0.5 / kPointsPerDecade), 100.0 * fastest, kPointsPerDecade};
  if (loop.discrete()) grid.w_max_rad_s = std::min(grid.w_max_rad_s, M_PI / loop.sample_time_s);
  if (grid.w_min_rad_s >= grid.w_max_rad_s) grid.w_min_rad_s = 1e-3 * grid.w_max_rad_s;
  return grid;
}

// The grid's points without those that fall on a pole of the loop (an undamped open-loop mode, as the
// gravity-gradient plant's along-track oscillation): L is infinite there, and S = 0, T = I are limits.
LoopSamples sample(const FrequencyResponse& loop, const FrequencyGrid& grid) {
  LoopSamples out;
  const std::vector<double> points = grid.points();
  out.w_rad_s.reserve(points.size());
  out.L.reserve(points.size());
  for (double w : points) {
    std::optional<MatrixXcd> L = loop.try_at(w);
    if (!L) continue;
    out.w_rad_s.push_back(w);
    out.L.push_back(*std::move(L));
  }
  if (out.w_rad_s.size() < 2)
    throw control::InvalidInputError("analysis: fewer than two grid points are not poles of the loop");
  return out;
}

std::complex<double> channel_loop(const MatrixXcd& L, int channel) {
  const Index m = L.rows();
  if (L.cols() != m || channel < 0 || channel >= m)
    throw control::InvalidInputError("analysis: channel_loop needs a square loop and a channel in range");
  return with_square(L, [&](const auto& Ls) {
    using Square = std::decay_t<decltype(Ls)>;
    // (I + L E) has the columns of I + L but column `channel` of I: L E is L with that column zeroed.
    Square I_plus_LE = Square::Identity(m, m) + Ls;
    I_plus_LE.col(channel) = Square::Identity(m, m).col(channel);
    Square closed_others = Ls.col(channel);  // only column `channel` of (I + L E)^-1 L is needed
    if (!detail::solve_in_place(I_plus_LE, closed_others, 0.0)) return std::complex<double>(kInf, 0.0);
    return closed_others(channel, 0);
  });
}

std::complex<double> channel_loop(const StateSpace& loop, int channel, double w) {
  return channel_loop(frequency_response(loop, w), channel);
}

std::vector<ChannelMargins> channel_margins(const FrequencyResponse& loop, const LoopSamples& samples) {
  const StateSpace& system = loop.system();
  const std::vector<double>& w = samples.w_rad_s;
  std::vector<ChannelMargins> out;
  for (int ch = 0; ch < static_cast<int>(system.inputs()); ++ch) {
    ChannelMargins m;
    m.channel = ch;
    const auto l = [&](double x) { return channel_loop(loop.at(x), ch); };
    const auto imag = [&](double x) { return l(x).imag(); };
    const auto mag_minus_one = [&](double x) { return std::abs(l(x)) - 1.0; };
    const auto phase_crossover = [&](double wc, std::complex<double> at) {
      if (!(at.real() < 0.0)) return;
      const double factor = 1.0 / std::abs(at);
      if (factor > 1.0 && (!m.gain_margin_upper || factor < *m.gain_margin_upper)) {
        m.gain_margin_upper = factor;
        m.phase_crossover_rad_s = wc;
      }
      if (factor < 1.0 && (!m.gain_margin_lower || factor > *m.gain_margin_lower)) m.gain_margin_lower = factor;
    };
    // w = 0 and (discrete) the Nyquist frequency: l is real there, a crossover when negative. The
    // response is infinite at an integrator: no crossover then.
    for (double w_end : {0.0, system.discrete() ? M_PI / system.sample_time_s : -1.0}) {
      if (w_end < 0.0) continue;
      try {
        phase_crossover(w_end, l(w_end));
      } catch (const control::InvalidInputError&) {
      }
    }
    std::complex<double> prev = channel_loop(samples.L[0], ch);
    for (std::size_t k = 1; k < w.size(); ++k) {
      const std::complex<double> cur = channel_loop(samples.L[k], ch);
      if ((prev.imag() < 0.0) != (cur.imag() < 0.0)) {
        const std::optional<double> wc = bisect(imag, w[k - 1], w[k]);
        if (wc) {
          const std::complex<double> at = l(*wc);
          if (std::abs(at.imag()) <= 1e-6 * std::abs(at)) phase_crossover(*wc, at);  // not a flip at a pole
        }
      }
      if ((std::abs(prev) < 1.0) != (std::abs(cur) < 1.0)) {
        const std::optional<double> wc = bisect(mag_minus_one, w[k - 1], w[k]);
        if (wc && std::abs(std::abs(l(*wc)) - 1.0) <= 1e-6) {
          double pm = 180.0 + std::arg(l(*wc)) * 180.0 / M_PI;
          if (pm > 180.0) pm -= 360.0;
          if (!m.phase_margin_deg || std::abs(pm) < std::abs(*m.phase_margin_deg)) {
            m.phase_margin_deg = pm;
            m.gain_crossover_rad_s = *wc;
          }
        }
      }
      prev = cur;
    }
    out.push_back(m);
  }
  return out;
}

std::vector<ChannelMargins> channel_margins(const StateSpace& loop, const FrequencyGrid& grid) {
  const FrequencyResponse response(loop);
  return channel_margins(response, sample(response, grid));
}

DiskMargin disk_from_alpha(double alpha, double sigma) {
  DiskMargin d;
  d.sigma = sigma;
  d.alpha = alpha;
  d.gain_lower = std::max(0.0, (2.0 - (1.0 - sigma) * alpha) / (2.0 + (1.0 + sigma) * alpha));
  const double den = 2.0 - (1.0 + sigma) * alpha;
  d.gain_upper = den > 0.0 ? (2.0 + (1.0 - sigma) * alpha) / den : kInf;
  double c;
  if (d.gain_lower <= 0.0)
    c = -1.0;
  else if (std::isinf(d.gain_upper))
    c = d.gain_lower;
  else
    c = (1.0 + d.gain_lower * d.gain_upper) / (d.gain_lower + d.gain_upper);
  d.phase_deg = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
  return d;
}

std::vector<DiskMargin> disk_margins(const FrequencyResponse& loop, const std::vector<double>& sigmas,
                                     const LoopSamples& samples) {
  std::vector<DiskMargin> out;
  if (!closed_loop_stable(loop.system())) {
    for (const double sigma : sigmas) out.push_back(disk_from_alpha(0.0, sigma));
    return out;
  }
  const Index m = loop.system().inputs();
  // sigma_max(S + (sigma - 1)/2 I) for each skew at one point: S formed once for all of them.
  const auto peaks_of = [&](const MatrixXcd& L, double* peaks, std::size_t first, std::size_t count) {
    with_square(L, [&](const auto& Ls) {
      using Square = std::decay_t<decltype(Ls)>;
      const Square S = sensitivity(Ls);
      for (std::size_t i = first; i < first + count; ++i)
        peaks[i - first] = max_singular_value(Square(S + 0.5 * (sigmas[i] - 1.0) * Square::Identity(m, m)));
      return 0;
    });
  };
  const std::vector<double>& w = samples.w_rad_s;
  const std::size_t skews = sigmas.size();
  std::vector<double> v(w.size() * skews);  // v[k * skews + i]: skew i at sample k
  for (std::size_t k = 0; k < w.size(); ++k) peaks_of(samples.L[k], &v[k * skews], 0, skews);
  for (std::size_t i = 0; i < skews; ++i) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < w.size(); ++k)
      if (v[k * skews + i] > v[best * skews + i]) best = k;
    double w_peak = w[best];
    double value = v[best * skews + i];
    const auto peak = [&](double x) {
      double p = 0.0;
      peaks_of(loop.at(x), &p, i, 1);
      return p;
    };
    if (best > 0 && best + 1 < w.size()) value = std::max(value, golden_max(peak, w[best - 1], w[best + 1], &w_peak));
    DiskMargin d = disk_from_alpha(1.0 / value, sigmas[i]);
    d.peak_frequency_rad_s = w_peak;
    out.push_back(d);
  }
  return out;
}

DiskMargin disk_margin(const FrequencyResponse& loop, double sigma, const LoopSamples& samples) {
  return disk_margins(loop, {sigma}, samples).front();
}

DiskMargin disk_margin(const StateSpace& loop, double sigma, const FrequencyGrid& grid) {
  const FrequencyResponse response(loop);
  return disk_margin(response, sigma, sample(response, grid));
}

SingularValueCurves sensitivity_singular_values(const LoopSamples& samples) {
  SingularValueCurves out;
  out.w_rad_s = samples.w_rad_s;
  out.sensitivity.reserve(samples.L.size());
  out.complementary_sensitivity.reserve(samples.L.size());
  for (const MatrixXcd& L : samples.L) {
    with_square(L, [&](const auto& Ls) {
      using Square = std::decay_t<decltype(Ls)>;
      const Square S = sensitivity(Ls);  // the curves: every singular value, by a Jacobi SVD
      // T = L (I + L)^-1 = L S, not I - S: where |L| is small (above the bandwidth) I - S cancels, and its
      // relative error grows as eps / |T| (1e-10 at |T| = 1e-6).
      const Square T = Ls * S;
      out.sensitivity.push_back(Eigen::JacobiSVD<Square>(S).singularValues());
      out.complementary_sensitivity.push_back(Eigen::JacobiSVD<Square>(T).singularValues());
      return 0;
    });
  }
  return out;
}

SingularValueCurves sensitivity_singular_values(const StateSpace& loop, const FrequencyGrid& grid) {
  const FrequencyResponse response(loop);
  return sensitivity_singular_values(sample(response, grid));
}

MatrixXd closed_loop_matrix(const StateSpace& loop) {
  const Index m = loop.inputs();
  const MatrixXd I_plus_D = MatrixXd::Identity(m, m) + loop.D;
  return loop.A - loop.B * I_plus_D.partialPivLu().solve(loop.C);
}

bool closed_loop_stable(const StateSpace& loop) {
  validate(loop);
  if (loop.states() == 0) return true;
  const Eigen::VectorXcd eig = closed_loop_matrix(loop).eigenvalues();
  for (Index i = 0; i < eig.size(); ++i) {
    if (loop.discrete() ? std::abs(eig(i)) >= 1.0 : eig(i).real() >= 0.0) return false;
  }
  return true;
}

}  // namespace srpctl::analysis
