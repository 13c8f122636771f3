// Fixed-point scaling and quantization (quantize.hpp).
#include "srpctl/gaingen/quantize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "srpctl/control/errors.hpp"
#include "srpctl/firmware/fixed_point.hpp"

namespace srpctl::gaingen {

namespace {

constexpr double kRawMax = 2147483647.0;  // 2^31 - 1

// To nearest, ties toward +infinity, as the firmware's Q<F>::from_double (fixed_point.hpp): the floor and
// the exact fraction v - floor(v) (floor(v + 1/2) would round 0.5 - 2^-54 up).
double round_nearest(double v) {
  const double f = std::floor(v);
  return v - f >= 0.5 ? f + 1.0 : f;
}

// The format at which a coefficient of a sum with result format out_frac_bits, multiplying a signal of
// signal_frac_bits, puts the sum's binary point on the int64's word boundary (quantize.hpp), capped at
// Q32, the finest int32 format.
constexpr int word_boundary_frac_bits(int out_frac_bits, int signal_frac_bits) {
  return std::min(32, 32 + out_frac_bits - signal_frac_bits);
}

// Quantizes at the most fractional bits that hold the largest entry, at most max_frac_bits.
QuantizedMatrix quantize_matrix(const std::string& name, const Eigen::MatrixXd& scaled, int max_frac_bits) {
  QuantizedMatrix q;
  q.name = name;
  q.scaled = scaled;
  q.max_abs = scaled.size() == 0 ? 0.0 : scaled.cwiseAbs().maxCoeff();
  int f = max_frac_bits;
  if (q.max_abs > 0.0) {
    // The most fractional bits that keep round(max_abs * 2^F) within int32.
    while (f >= 0 && round_nearest(std::ldexp(q.max_abs, f)) > kRawMax) --f;
    if (f < 0) {
      throw control::InfeasibleError("fixed point: the scaled " + name + " table has an entry of " +
                                     std::to_string(q.max_abs) +
                                     ", beyond int32 in any Q format; widen the declared [firmware] ranges");
    }
  }
  q.frac_bits = f;
  q.raw = scaled.unaryExpr([f](double v) { return round_nearest(std::ldexp(v, f)); });
  q.max_error = scaled.size() == 0 ? 0.0 : (std::ldexp(1.0, -f) * q.raw - scaled).cwiseAbs().maxCoeff();
  return q;
}

// One int64 sum of the step (quantize.hpp): the coefficient matrices of its product kinds, the columns
// of each that the step reads (the structural zeros are not read) and the format of the signal they
// multiply.
struct SumKind {
  QuantizedMatrix* m;
  Eigen::Index cols;
  int signal_frac_bits;
};

// Row r of the sum fits in int64 for every signal (the bound of quantize.hpp): sum * 2^31 <= L, i.e.
// sum <= floor(L / 2^31) with L = 2^63 - 1 - 2^(s-1), in uint64; a term beyond that limit (< 2^32) alone
// fails at once, so no partial sum can wrap. The value term, if any, is in the result's format.
bool row_fits(const std::vector<SumKind>& kinds, Eigen::Index r, int out_frac_bits, bool value_term) {
  int f_acc = out_frac_bits;
  for (const SumKind& k : kinds) f_acc = std::max(f_acc, k.m->frac_bits + k.signal_frac_bits);
  const int s = f_acc - out_frac_bits;
  const std::uint64_t limit = ((~std::uint64_t{0} >> 1) - (s > 0 ? std::uint64_t{1} << (s - 1) : 0u)) >> 31;
  std::uint64_t sum = 0;
  auto add = [&](double magnitude, int shift) {
    if (magnitude == 0.0) return true;
    if (shift > 32) return false;
    sum += static_cast<std::uint64_t>(magnitude) << shift;  // magnitude <= 2^31
    return sum <= limit;
  };
  if (value_term && !fw::detail::value_outside_sum(s, s) && !add(1.0, s)) return false;
  for (const SumKind& k : kinds)
    for (Eigen::Index c = 0; c < k.cols; ++c)
      if (!add(std::fabs(k.m->raw(r, c)), f_acc - k.m->frac_bits - k.signal_frac_bits)) return false;
  return true;
}

// Lowers the format of the sum's finest coefficient matrix until every row fits (quantize.hpp).
void ensure_headroom(std::vector<SumKind> kinds, int out_frac_bits, bool value_term) {
  const Eigen::Index rows = kinds.front().m->raw.rows();
  for (Eigen::Index r = 0; r < rows; ++r) {
    while (!row_fits(kinds, r, out_frac_bits, value_term)) {
      QuantizedMatrix* finest = kinds.front().m;
      for (const SumKind& k : kinds)
        if (k.m->frac_bits > finest->frac_bits) finest = k.m;
      if (finest->frac_bits == 0) {
        throw control::InfeasibleError(
            "fixed point: the scaled " + finest->name +
            " table overflows the firmware's int64 sums in any Q format; widen the declared [firmware] ranges");
      }
      *finest = quantize_matrix(finest->name, finest->scaled, finest->frac_bits - 1);
    }
  }
}

Eigen::MatrixXd value(const QuantizedMatrix& q) { return std::ldexp(1.0, -q.frac_bits) * q.raw; }

// Largest distance of each eigenvalue of `b` to the nearest eigenvalue of `a`.
double max_shift(const ComplexList& a, const ComplexList& b) {
  double worst = 0.0;
  for (const auto& z : b) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& w : a) nearest = std::min(nearest, std::abs(z - w));
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace

QuantizedDesign quantize(const Design& d, const mission::Mission& m) {
  const mission::FirmwareSection& fw = m.firmware;
  const Eigen::Index n = d.plant.A.rows();
  const Eigen::Index nu = d.plant.B.cols();
  const Eigen::Index p = d.plant.C.rows();
  const Eigen::Index nz = d.observer.A.rows();
  const Eigen::Index q = nz - n;

  QuantizedDesign out;
  out.state_range = Eigen::VectorXd(nz);
  out.state_range.head(n) = *fw.state_error_range;
  if (q > 0) out.state_range.tail(q) = *fw.disturbance_range;
  out.measurement_range = *fw.output_error_range;
  out.command_range = *fw.command_range;

  const Eigen::MatrixXd s = out.state_range.asDiagonal();
  const Eigen::MatrixXd s_inv = out.state_range.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd sy = out.measurement_range.asDiagonal();
  const Eigen::MatrixXd sy_inv = out.measurement_range.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd su = out.command_range.asDiagonal();
  const Eigen::MatrixXd su_inv = out.command_range.cwiseInverse().asDiagonal();

  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(nz, nu);
  gamma.topRows(n) = d.Bd;
  constexpr int kZ = kStateFracBits, kY = kMeasurementFracBits, kU = kCommandFracBits;
  out.phi_minus_i = quantize_matrix("phi_minus_i", s_inv * (d.observer.A - Eigen::MatrixXd::Identity(nz, nz)) * s,
                                    word_boundary_frac_bits(kZ, kZ));
  out.gamma = quantize_matrix("gamma", s_inv * gamma * su, word_boundary_frac_bits(kZ, kU));
  out.c = quantize_matrix("c", sy_inv * d.observer.C * s, word_boundary_frac_bits(kY, kZ));
  out.l = quantize_matrix("l", s_inv * d.observer.L * sy, word_boundary_frac_bits(kZ, kY));
  out.k = quantize_matrix("k", su_inv * d.K_augmented * s, word_boundary_frac_bits(kU, kZ));
  out.init = quantize_matrix("init", s_inv * d.init * sy, word_boundary_frac_bits(kZ, kY));
  // int64 headroom of the step's sums (quantize.hpp), on the rows and columns the step reads.
  ensure_headroom({{&out.phi_minus_i, nz, kZ}, {&out.gamma, nu, kU}}, kZ, true);
  ensure_headroom({{&out.c, n, kZ}}, kY, true);
  ensure_headroom({{&out.l, p, kY}}, kZ, true);
  ensure_headroom({{&out.init, p, kY}}, kZ, false);
  ensure_headroom({{&out.k, nz, kZ}}, kU, false);

  // The loop in scaled units, state [x_s; z_s]: plant x_s+ = S_x^-1 (A_d S_x x_s + B_d S_u u_s),
  // u_s = -K z_s, observer z_s+ = (I - L C)(z_s + (Phi - I) z_s + Gamma u_s) + L y_s, y_s = S_y^-1 C S_x x_s.
  const Eigen::MatrixXd sx = s.topLeftCorner(n, n);
  const Eigen::MatrixXd sx_inv = s_inv.topLeftCorner(n, n);
  const Eigen::MatrixXd a_x = sx_inv * d.Ad * sx;
  const Eigen::MatrixXd b_x = sx_inv * d.Bd * su;
  const Eigen::MatrixXd c_x = sy_inv * d.plant.C * sx;
  const Eigen::MatrixXd phi_q = Eigen::MatrixXd::Identity(nz, nz) + value(out.phi_minus_i);
  const Eigen::MatrixXd gamma_q = value(out.gamma);
  const Eigen::MatrixXd c_q = value(out.c);
  const Eigen::MatrixXd l_q = value(out.l);
  const Eigen::MatrixXd k_q = value(out.k);
  const Eigen::MatrixXd correct = Eigen::MatrixXd::Identity(nz, nz) - l_q * c_q;
  Eigen::MatrixXd loop = Eigen::MatrixXd::Zero(n + nz, n + nz);
  loop.topLeftCorner(n, n) = a_x;
  loop.topRightCorner(n, nz) = -b_x * k_q;
  loop.bottomLeftCorner(nz, n) = l_q * c_x;
  loop.bottomRightCorner(nz, nz) = correct * (phi_q - gamma_q * k_q);
  const Eigen::VectorXcd ev = loop.eigenvalues();
  // The q disturbance states are unobservable from the plant in this loop (no disturbance acts on
  // it here): their modes sit at the observer's disturbance poles and count like the rest.
  out.loop_eigenvalues = ComplexList(ev.data(), ev.data() + ev.size());
  out.loop_spectral_radius = spectral_radius(out.loop_eigenvalues);
  ComplexList exact = d.controller_eigenvalues;
  exact.insert(exact.end(), d.observer.eigenvalues.begin(), d.observer.eigenvalues.end());
  out.max_loop_eigenvalue_shift = max_shift(exact, out.loop_eigenvalues);
  if (out.loop_spectral_radius >= 1.0) {
    throw control::InfeasibleError("fixed point: the loop with quantized tables is unstable (spectral radius " +
                                   std::to_string(out.loop_spectral_radius) + "); widen or narrow the ranges");
  }

  // Rounding injection, element-wise worst case per step in stored units (half an LSB: 2^-30 for the
  // estimate, 2^-31 for the innovation and the command): z gets (I - L C) r_zbar + L r_innovation + r_z,
  // u gets r_u.
  const double half_lsb_z = std::ldexp(0.5, -kZ);
  const double half_lsb_y = std::ldexp(0.5, -kY);
  const double half_lsb_u = std::ldexp(0.5, -kU);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n + nz);
  w.tail(nz) = half_lsb_z * (correct.cwiseAbs().rowwise().sum() + Eigen::VectorXd::Ones(nz)) +
               half_lsb_y * l_q.cwiseAbs().rowwise().sum();
  // r_u enters the plant through b_x and the observer through Gamma: fold it into the injection.
  w.head(n) += half_lsb_u * b_x.cwiseAbs().rowwise().sum();
  w.tail(nz) += half_lsb_u * (correct * gamma_q).cwiseAbs().rowwise().sum();
  Eigen::VectorXd bound = w;
  Eigen::MatrixXd power = loop;
  out.rounding_bound_converged = false;
  for (int t = 1; t < 4000000; ++t) {
    const Eigen::VectorXd term = power.cwiseAbs() * w;
    bound += term;
    if (term.maxCoeff() <= 1e-12 * bound.maxCoeff()) {
      out.rounding_bound_converged = true;
      break;
    }
    power = loop * power;
  }
  out.rounding_bound_state = sx * bound.head(n);
  out.rounding_bound_command = su * (k_q.cwiseAbs() * bound.tail(nz) + half_lsb_u * Eigen::VectorXd::Ones(nu));

  out.measurement_scale = out.measurement_range.cwiseInverse();
  out.command_unit = out.command_range;
  const Eigen::VectorXd u_max_si =
      m.actuators.max_acceleration_m_s2 ? *m.actuators.max_acceleration_m_s2 : out.command_range;
  out.u_max_raw = (u_max_si.cwiseQuotient(out.command_range) * std::ldexp(1.0, kU)).unaryExpr([](double v) {
    return std::min(round_nearest(v), kRawMax);
  });
  out.y_max_raw = Eigen::VectorXd::Constant(p, std::ldexp(1.0, kY));  // the declared range itself
  const double gate_si = fw.innovation_gate_m ? *fw.innovation_gate_m : std::numeric_limits<double>::infinity();
  out.gate_raw = (gate_si * out.measurement_scale * std::ldexp(1.0, kY)).unaryExpr([](double v) {
    return std::min(round_nearest(v), kRawMax);
  });
  out.norm_limited = m.actuators.max_norm_m_s2.has_value();
  const double s_ref = out.command_range.maxCoeff();
  out.norm_weight_raw = (out.command_range / s_ref * std::ldexp(1.0, kU)).unaryExpr(&round_nearest);
  out.max_norm_raw =
      out.norm_limited ? std::min(std::floor(*m.actuators.max_norm_m_s2 / s_ref * std::ldexp(1.0, kU)), kRawMax) : 0.0;
  if (out.norm_limited && out.max_norm_raw < 1.0) {
    throw control::InfeasibleError(
        "fixed point: actuators.max_norm is below one LSB of the stored command; narrow the declared command range");
  }
  return out;
}

}  // namespace srpctl::gaingen
