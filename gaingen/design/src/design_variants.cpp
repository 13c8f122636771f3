// hostsim's state-feedback and estimation-only designs (design_variants.hpp).
#include "srpctl/gaingen/design_variants.hpp"

#include "srpctl/gaingen/loop_report.hpp"

namespace srpctl::gaingen {

VariantDesign full_state_feedback_design(const mission::Mission& mission) {
  VariantDesign v{without_disturbance_states(mission), {}};
  v.design = design(v.mission);
  Design& d = v.design;
  const Eigen::Index n = d.plant.A.rows();
  d.observer.A = d.Ad;
  d.observer.C = Eigen::MatrixXd::Identity(n, n);
  d.observer.L = Eigen::MatrixXd::Identity(n, n);
  d.init = Eigen::MatrixXd::Identity(n, n);
  d.K_augmented = d.K;
  v.mission.firmware.output_error_range = v.mission.firmware.state_error_range;
  v.mission.firmware.innovation_gate_m.reset();
  return v;
}

VariantDesign estimation_only_design(const mission::Mission& mission) {
  VariantDesign v{without_disturbance_states(mission), {}};
  v.design = design(v.mission);
  v.design.K_augmented.setZero();
  v.mission.firmware.output_error_range.reset();
  return v;
}

}  // namespace srpctl::gaingen
