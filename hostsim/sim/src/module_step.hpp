// The firmware step of a loaded module as the sample loop's StepFn (fly.hpp): SI in, SI out
// (firmware_module.hpp). Private to hostsim/sim: fly_method flies it, and SameInputComparison (fixed_point.hpp)
// steps a second lane with it beside the double reference.
#pragma once

#include <memory>
#include <vector>

#include "fly.hpp"
#include "srpctl/hostsim/firmware_module.hpp"
#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim::detail {

class ModuleStep {
 public:
  /// The lane of `a` of a prepared method (not open-loop) with a controller of its own. Throws Unsupported for
  /// q31 when the method has no q31 tables. `estimate`, `counters`: whether the caller reads them
  /// (Scenario::record_trace, record_firmware_io); a Monte Carlo run reads neither, and is spared the two calls.
  ModuleStep(const PreparedMethod& prepared, mission::Arithmetic a, bool estimate, bool counters);
  // The controller lives in storage_, constructed in place by the module: not copied.
  ModuleStep(const ModuleStep&) = delete;
  ModuleStep& operator=(const ModuleStep&) = delete;

  /// The step of the next sample (k = 0, 1, ... in call order): y the raw measurement for a physical plant (fly.hpp,
  /// raw_measurement), the deviation for an explicit one.
  StepOutput operator()(const MeasurementVector& y, bool valid);
  /// fly.hpp's StepFn: the deviation is the firmware's own to form.
  StepOutput operator()(const MeasurementVector& y, const MeasurementVector& /*deviation*/, bool valid) {
    return (*this)(y, valid);
  }
  /// The controller's counters now.
  fw::StepCounters counters() const;

 private:
  std::shared_ptr<const FirmwareModule> module_;
  const ModuleLane* lane_;
  std::vector<double> storage_;  // the controller (double-aligned)
  Eigen::Index nu_, nz_;
  bool estimate_, counters_;
  // Physical plants: the measurement is the raw one and the firmware subtracts its guidance arc (step_guided) at
  // sample k_, the calls' count (one per sample, in order).
  bool guided_ = false;
  std::uint32_t k_ = 0;
};

}  // namespace srpctl::hostsim::detail
