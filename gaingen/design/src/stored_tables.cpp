// The one mapping from a design to the stored tables (stored_tables.hpp).
#include "srpctl/gaingen/stored_tables.hpp"

#include <limits>
#include <stdexcept>

#include "srpctl/gaingen/table_layout.hpp"

namespace srpctl::gaingen {

namespace {

Eigen::VectorXd limit_or(const std::optional<Eigen::VectorXd>& v, Eigen::Index size, double huge) {
  return v ? *v : Eigen::VectorXd::Constant(size, huge);
}

Eigen::MatrixXd scalar(double v) { return Eigen::MatrixXd::Constant(1, 1, v); }

}  // namespace

TableDimensions table_dimensions(const Design& d) {
  const Eigen::Index n = d.plant.A.rows();
  const Eigen::Index nz = d.observer.A.rows();
  return TableDimensions{n, nz - n, d.plant.B.cols(), d.observer.C.rows(), nz};
}

StoredTables stored_tables(const Design& d, const mission::Mission& m, mission::Arithmetic a,
                           const QuantizedDesign* q) {
  const TableDimensions dims = table_dimensions(d);
  const Eigen::Index n = dims.plant_states, nz = dims.states, nu = dims.inputs, ny = dims.outputs;
  const auto degraded_after = static_cast<double>(m.firmware.max_consecutive_rejections);
  StoredTables t;
  t.arithmetic = a;
  auto& f = t.fields;
  if (a != mission::Arithmetic::q31) {
    const double huge = a == mission::Arithmetic::float64 ? std::numeric_limits<double>::max()
                                                          : static_cast<double>(std::numeric_limits<float>::max());
    const Eigen::VectorXd u_max = limit_or(m.actuators.max_acceleration_m_s2, nu, huge);
    const Eigen::VectorXd y_max = limit_or(m.firmware.output_error_range, ny, huge);
    const double gate = m.firmware.innovation_gate_m ? *m.firmware.innovation_gate_m : huge;
    f.push_back(
        {"phi_minus_i", StoredField::Kind::kMatrix,
         phi_minus_i_plant_rows(d.observer.A - Eigen::MatrixXd::Identity(nz, nz), n, "gains.hpp: observer.A - I")});
    f.push_back({"gamma", StoredField::Kind::kMatrix, d.Bd});
    f.push_back({"minus_c", StoredField::Kind::kMatrix,
                 -c_plant_columns(d.observer.C, n, "gains.hpp: observer.C")});  // negation is exact
    f.push_back({"l", StoredField::Kind::kMatrix, d.observer.L});
    f.push_back({"minus_k", StoredField::Kind::kMatrix, -d.K_augmented});
    f.push_back({"init", StoredField::Kind::kMatrix, d.init});
    f.push_back({"u_min", StoredField::Kind::kVector, -u_max});
    f.push_back({"u_max", StoredField::Kind::kVector, u_max});
    f.push_back({"norm_limited", StoredField::Kind::kFlag, scalar(m.actuators.max_norm_m_s2 ? 1.0 : 0.0)});
    f.push_back(
        {"max_norm", StoredField::Kind::kScalar, scalar(m.actuators.max_norm_m_s2.value_or(0.0))});  // [m/s^2], W = I
    f.push_back({"norm_weight", StoredField::Kind::kVector, Eigen::VectorXd::Ones(nu)});
    f.push_back({"y_min", StoredField::Kind::kVector, -y_max});
    f.push_back({"y_max", StoredField::Kind::kVector, y_max});
    f.push_back({"innovation_gate", StoredField::Kind::kVector, Eigen::VectorXd::Constant(ny, gate)});
    f.push_back({"degraded_after", StoredField::Kind::kCount, scalar(degraded_after)});
    f.push_back({"measurement_scale", StoredField::Kind::kBoundary, Eigen::VectorXd::Ones(ny)});
    f.push_back({"command_unit", StoredField::Kind::kBoundary, Eigen::VectorXd::Ones(nu)});
    return t;
  }
  if (q == nullptr) throw std::invalid_argument("stored_tables: q31 tables need the quantized design");
  f.push_back({"phi_minus_i", StoredField::Kind::kMatrix,
               phi_minus_i_plant_rows(q->phi_minus_i.raw, n, "gains.hpp: quantized phi_minus_i"),
               q->phi_minus_i.frac_bits});
  f.push_back({"gamma", StoredField::Kind::kMatrix, gamma_plant_rows(q->gamma.raw, n, "gains.hpp: quantized gamma"),
               q->gamma.frac_bits});
  f.push_back(
      {"minus_c", StoredField::Kind::kMatrix, -c_plant_columns(q->c.raw, n, "gains.hpp: quantized c"), q->c.frac_bits});
  f.push_back({"l", StoredField::Kind::kMatrix, q->l.raw, q->l.frac_bits});
  f.push_back({"minus_k", StoredField::Kind::kMatrix, -q->k.raw, q->k.frac_bits});
  f.push_back({"init", StoredField::Kind::kMatrix, q->init.raw, q->init.frac_bits});
  f.push_back({"u_min", StoredField::Kind::kVector, -q->u_max_raw, kCommandFracBits});
  f.push_back({"u_max", StoredField::Kind::kVector, q->u_max_raw, kCommandFracBits});
  f.push_back({"norm_limited", StoredField::Kind::kFlag, scalar(q->norm_limited ? 1.0 : 0.0)});
  f.push_back({"max_norm", StoredField::Kind::kScalar, scalar(q->max_norm_raw),
               kCommandFracBits});  // stored units (quantize.hpp)
  f.push_back({"norm_weight", StoredField::Kind::kVector, q->norm_weight_raw, kCommandFracBits});
  f.push_back({"y_min", StoredField::Kind::kVector, -q->y_max_raw, kMeasurementFracBits});
  f.push_back({"y_max", StoredField::Kind::kVector, q->y_max_raw, kMeasurementFracBits});
  f.push_back({"innovation_gate", StoredField::Kind::kVector, q->gate_raw, kMeasurementFracBits});
  f.push_back({"degraded_after", StoredField::Kind::kCount, scalar(degraded_after)});
  f.push_back({"measurement_scale", StoredField::Kind::kBoundary, q->measurement_scale});
  f.push_back({"command_unit", StoredField::Kind::kBoundary, q->command_unit});
  return t;
}

}  // namespace srpctl::gaingen
