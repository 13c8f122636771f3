// The firmware's gain tables built at run time from a gaingen design: the same fw::Gains aggregate that
// `gaingen design` emits as constexpr gains.hpp (gaingen/design/src/emit_header.cpp), with the same
// values bit for bit (tests/host/hostsim/gains_from_design_test.cpp compares against the generated
// headers of the shipped missions). This is the one place that maps a Design onto the tables:
//   phi_minus_i = the plant rows of observer.A - I,  gamma = B_d,  c = the plant columns of observer.C,
//   l = observer.L,
//   k = K_augmented,  init = Design::init,
//   u_max = actuators.max_acceleration (else the type's largest value), u_min = -u_max,
//   y_max = firmware.output_error_range (else largest), y_min = -y_max,
//   innovation_gate = firmware.innovation_gate (else largest), degraded_after = max_consecutive_rejections,
//   measurement_scale = command_unit = 1   (IEEE: signals in SI units).
// IEEE float tables are the double values rounded to nearest (what the emitted "%af" literals are).
// Q tables (Formats::PhiMinusI = fw::Q<F> ...) take QuantizedDesign's raw integers and boundary scales;
// each Formats' F must equal the QuantizedDesign's frac_bits (checked: std::invalid_argument).
// The parts of Phi - I, Gamma and C the tables do not store (gaingen/table_layout.hpp) must be zero in the
// design and the quantized design (checked: std::invalid_argument naming the matrix and the entry).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "srpctl/firmware/gains.hpp"
#include "srpctl/firmware/scalar.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/gaingen/table_layout.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

namespace detail {

// The number of members of an aggregate: the most AnyField initializers T{...} accepts (each AnyField
// converts to any member type, so it initializes one whole member). Used to notice at compile time that
// fw::Gains gained a member this file does not fill.
struct AnyField {
  template <typename T>
  constexpr operator T() const noexcept {
    return T{};
  }
};
template <typename T, typename... A>
constexpr auto can_brace_init(int) -> decltype(T{std::declval<A>()...}, true) {
  return true;
}
template <typename T, typename... A>
constexpr bool can_brace_init(...) {
  return false;
}
template <typename T, typename... A>
constexpr std::size_t aggregate_fields() {
  if constexpr (can_brace_init<T, A..., AnyField>(0)) {
    return aggregate_fields<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}

template <typename T>
T ieee_value(double v) {
  return static_cast<T>(v);
}

template <typename T, std::size_t R, std::size_t C>
void fill_ieee(fw::Mat<T, R, C>& out, const Eigen::MatrixXd& m, const char* name) {
  if (m.rows() != static_cast<Eigen::Index>(R) || m.cols() != static_cast<Eigen::Index>(C))
    throw std::invalid_argument(std::string("gains_from_design: ") + name + " is " + std::to_string(m.rows()) + "x" +
                                std::to_string(m.cols()) + ", the table " + std::to_string(R) + "x" + std::to_string(C));
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t c = 0; c < C; ++c)
      out[r][c] = ieee_value<T>(m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)));
}

// `raw`: q's raws, or the part of them the table stores (table_layout.hpp).
template <typename QT, std::size_t R, std::size_t C>
void fill_q(fw::Mat<QT, R, C>& out, const gaingen::QuantizedMatrix& q, const Eigen::MatrixXd& raw) {
  if (q.frac_bits != QT::kFracBits)
    throw std::invalid_argument("gains_from_design: " + q.name + " is Q" + std::to_string(q.frac_bits) +
                                " in the design, Q" + std::to_string(QT::kFracBits) + " in the table type");
  if (raw.rows() != static_cast<Eigen::Index>(R) || raw.cols() != static_cast<Eigen::Index>(C))
    throw std::invalid_argument("gains_from_design: " + q.name + " has the wrong shape");
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t c = 0; c < C; ++c)
      out[r][c] = QT::from_raw(static_cast<std::int32_t>(raw(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c))));
}
template <typename QT, std::size_t R, std::size_t C>
void fill_q(fw::Mat<QT, R, C>& out, const gaingen::QuantizedMatrix& q) {
  fill_q(out, q, q.raw);
}

template <typename T, std::size_t N>
void fill_vec(fw::Vec<T, N>& out, const Eigen::VectorXd& v, double sign = 1.0) {
  if (v.size() != static_cast<Eigen::Index>(N)) throw std::invalid_argument("gains_from_design: a limit vector has the wrong size");
  for (std::size_t i = 0; i < N; ++i) {
    const double x = sign * v(static_cast<Eigen::Index>(i));
    if constexpr (fw::is_q_v<T>) {
      out[i] = T::from_raw(static_cast<std::int32_t>(x));  // raw integers
    } else {
      out[i] = static_cast<T>(x);
    }
  }
}

inline Eigen::VectorXd limit_or(const std::optional<Eigen::VectorXd>& v, Eigen::Index size, double huge) {
  return v ? *v : Eigen::VectorXd::Constant(size, huge);
}

}  // namespace detail

/// The tables of `design` in the arithmetic of `Formats` (IeeeFormats<double|float>, or the q31 Formats of
/// a generated header together with `quantized`). Throws std::invalid_argument if the dimensions or the
/// Q formats differ from the design's, or if the design breaks the structure the tables rely on.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
fw::Gains<Formats, NX, ND, NU, NY> gains_from_design(const gaingen::Design& design, const mission::Mission& mission,
                                                     const gaingen::QuantizedDesign* quantized = nullptr) {
  using G = fw::Gains<Formats, NX, ND, NU, NY>;
  static_assert(detail::aggregate_fields<G>() == 17,
                "fw::Gains has changed: fill its new members here as gaingen's emit_header does, and compare them in "
                "tests/host/hostsim/gains_from_design_test.cpp");
  constexpr std::size_t N = NX + ND;
  const Eigen::Index nz = design.observer.A.rows();
  constexpr Eigen::Index nx = static_cast<Eigen::Index>(NX);
  if (design.plant.A.rows() != static_cast<Eigen::Index>(NX) || nz != static_cast<Eigen::Index>(N) ||
      design.plant.B.cols() != static_cast<Eigen::Index>(NU) || design.observer.C.rows() != static_cast<Eigen::Index>(NY))
    throw std::invalid_argument("gains_from_design: the design's dimensions differ from the table's");
  G g{};
  g.degraded_after = static_cast<std::uint32_t>(mission.firmware.max_consecutive_rejections);
  using Command = typename Formats::Command;
  if constexpr (fw::is_ieee_v<Command>) {
    using T = Command;
    const double huge = static_cast<double>(std::numeric_limits<T>::max());
    detail::fill_ieee(g.phi_minus_i,
                      gaingen::phi_minus_i_plant_rows(design.observer.A - Eigen::MatrixXd::Identity(nz, nz), nx,
                                                      "gains_from_design: observer.A - I"),
                      "phi_minus_i");
    detail::fill_ieee(g.gamma, design.Bd, "gamma");
    detail::fill_ieee(g.minus_c, -gaingen::c_plant_columns(design.observer.C, nx, "gains_from_design: observer.C"), "minus_c");
    detail::fill_ieee(g.l, design.observer.L, "l");
    detail::fill_ieee(g.minus_k, -design.K_augmented, "minus_k");
    detail::fill_ieee(g.init, design.init, "init");
    const Eigen::VectorXd u_max = detail::limit_or(mission.actuators.max_acceleration_m_s2, NU, huge);
    const Eigen::VectorXd y_max = detail::limit_or(mission.firmware.output_error_range, NY, huge);
    const Eigen::VectorXd gate =
        Eigen::VectorXd::Constant(NY, mission.firmware.innovation_gate_m ? *mission.firmware.innovation_gate_m : huge);
    detail::fill_vec(g.u_min, u_max, -1.0);
    detail::fill_vec(g.u_max, u_max);
    detail::fill_vec(g.y_min, y_max, -1.0);
    detail::fill_vec(g.y_max, y_max);
    detail::fill_vec(g.innovation_gate, gate);
    detail::fill_vec(g.measurement_scale, Eigen::VectorXd::Ones(NY));
    detail::fill_vec(g.command_unit, Eigen::VectorXd::Ones(NU));
    // Norm limit in SI (gains.hpp: W = I for IEEE tables).
    g.norm_limited = mission.actuators.max_norm_m_s2.has_value();
    g.max_norm = static_cast<T>(mission.actuators.max_norm_m_s2.value_or(0.0));
    detail::fill_vec(g.norm_weight, Eigen::VectorXd::Ones(NU));
  } else {
    if (quantized == nullptr) throw std::invalid_argument("gains_from_design: fixed-point tables need the quantized design");
    const gaingen::QuantizedDesign& q = *quantized;
    detail::fill_q(g.phi_minus_i, q.phi_minus_i,
                   gaingen::phi_minus_i_plant_rows(q.phi_minus_i.raw, nx, "gains_from_design: quantized phi_minus_i"));
    detail::fill_q(g.gamma, q.gamma, gaingen::gamma_plant_rows(q.gamma.raw, nx, "gains_from_design: quantized gamma"));
    detail::fill_q(g.minus_c, q.c, -gaingen::c_plant_columns(q.c.raw, nx, "gains_from_design: quantized c"));
    detail::fill_q(g.l, q.l);
    detail::fill_q(g.minus_k, q.k, -q.k.raw);
    detail::fill_q(g.init, q.init);
    detail::fill_vec(g.u_min, q.u_max_raw, -1.0);
    detail::fill_vec(g.u_max, q.u_max_raw);
    detail::fill_vec(g.y_min, q.y_max_raw, -1.0);
    detail::fill_vec(g.y_max, q.y_max_raw);
    detail::fill_vec(g.innovation_gate, q.gate_raw);
    detail::fill_vec(g.measurement_scale, q.measurement_scale);
    detail::fill_vec(g.command_unit, q.command_unit);
    // Norm limit in stored units (quantize.hpp): raw Q30 limit and per-axis weights.
    g.norm_limited = q.norm_limited;
    g.max_norm = Command::from_raw(static_cast<std::int32_t>(q.max_norm_raw));
    detail::fill_vec(g.norm_weight, q.norm_weight_raw);
  }
  return g;
}

}  // namespace srpctl::hostsim
