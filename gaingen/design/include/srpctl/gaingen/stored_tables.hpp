// The tables of one arithmetic exactly as the firmware stores them (fw::Gains,
// firmware/include/srpctl/firmware/gains.hpp), as numbers: the one mapping from a gaingen design to the
// stored tables. emit_header prints them as gains.hpp's constexpr aggregates; to_gains (to_gains.hpp)
// builds the same fw::Gains at run time and compares tables member by member (fw::for_each_field), so
// neither can leave out a member the other has.
//
// The mapping (gains.hpp states the model):
//   phi_minus_i = the plant rows of observer.A - I,  gamma = B_d (plant rows),  minus_c = -(plant columns of C),
//   l = observer.L,  minus_k = -K_augmented,  init = Design::init,
//   u_max = actuators.max_acceleration (else the type's largest value), u_min = -u_max,
//   norm limit: actuators.max_norm (IEEE: in SI, weights 1; q31: quantize.hpp's raw limit and weights),
//   y_max = firmware.output_error_range (else largest), y_min = -y_max,
//   innovation_gate = firmware.innovation_gate (else largest), degraded_after = max_consecutive_rejections,
//   measurement_scale = command_unit = 1 (IEEE: signals in SI units), quantize.hpp's scales for q31.
// IEEE values are the design's doubles (a float lane rounds them to nearest where it is emitted or built);
// q31 values are QuantizedDesign's raw integers with their Q format. The parts of Phi - I, Gamma and C the
// tables do not store (table_layout.hpp) must be zero (std::invalid_argument naming the matrix and entry).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::gaingen {

struct StoredField {
  enum class Kind {
    kMatrix,    // Mat<T, R, C> of the arithmetic's types
    kVector,    // Vec<T, N> of the arithmetic's types
    kBoundary,  // Vec<double, N>: the boundary scales, double in every arithmetic
    kFlag,      // bool
    kCount,     // std::uint32_t
    kScalar,    // one value of the command type
  };
  std::string name;  // the fw::Gains member
  Kind kind;
  Eigen::MatrixXd value;  // vectors as one column, scalars as 1 x 1
  int frac_bits = 0;      // the Q format of a q31 field's raw integers (0: IEEE, or not a Q field)
};

struct StoredTables {
  mission::Arithmetic arithmetic = mission::Arithmetic::float64;
  std::vector<StoredField> fields;  // in fw::Gains member order
};

/// The dimensions of a design's tables, fw::Gains' template arguments (NX, ND, NU, NY), and N = NX + ND.
struct TableDimensions {
  Eigen::Index plant_states, disturbance_states, inputs, outputs, states;
};
/// outputs are the observer's measured outputs (every state for full-state tables).
TableDimensions table_dimensions(const Design& design);

/// The stored tables of `design` in arithmetic `a`; q31 needs the quantized design.
StoredTables stored_tables(const Design& design, const mission::Mission& mission, mission::Arithmetic a,
                           const QuantizedDesign* quantized = nullptr);

}  // namespace srpctl::gaingen
