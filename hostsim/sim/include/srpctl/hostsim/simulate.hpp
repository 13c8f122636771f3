// `hostsim run`: the methods of the paper's comparison flown against the truth model (scenario.hpp),
// every controlled one through the real firmware step (srpctl::fw::ObserverController, linked in:
// software in the loop) at the mission's sample time, in the chosen arithmetic.
//
// Methods (docs/design.md 2.4, docs/hostsim.md):
//   open-loop         no control; the sensor is still sampled (its readings are in the trace)
//   lqr               A: the firmware step with full-state tables (C = I, L = I, Init = I: the estimate is
//                     the measured state) measuring the true state exactly: u = -K x
//   observer          B: the plant-state (Luenberger) observer without disturbance states, K = 0,
//                     measurements not range-checked (the uncontrolled trajectory leaves every range)
//   observer-lqr      C: the same observer with the controller's K
//   observer-lqr-dob  C with constant disturbance states, cancelled by K_disturbance
//   hinf              the mission's observer with the H-infinity state feedback (controller.design = hinf)
// The controller gain of lqr, observer-lqr and observer-lqr-dob is the mission's controller.design
// ("lqr" or "place"; "lqr" when the mission says "hinf").
//
// One sample k (t_k = k T, k = 0 .. N, N = horizon / T):
//   measure y_k at t_k (sensor: bias, noise, quantization, dropout; lqr: the exact state),
//   step the firmware -> command c_k, thrusters apply u_k = sat(c_{k-delay}) over [t_k, t_k+1),
//   integrate the truth to t_k+1 with u_k held. The step at t_N is recorded, its command not applied.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/astro/dopri5.hpp"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/hostsim/firmware_module.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

enum class Method { open_loop, lqr, observer, observer_lqr, observer_lqr_dob, hinf };
inline constexpr Method kAllMethods[] = {Method::open_loop,        Method::lqr, Method::observer, Method::observer_lqr,
                                         Method::observer_lqr_dob, Method::hinf};

const char* to_string(Method method);
std::optional<Method> parse_method(const std::string& name);

/// Everything recorded at the samples k = 0 .. N (row-major per group).
struct Trace {
  Eigen::Index n = 0, nz = 0, nd = 0, nu = 0,
               ny = 0;  // state, estimate (0 open loop), disturbance estimate, inputs, outputs
  long rows = 0;
  bool full_state = false;      // the measurement is the whole state (method lqr)
  std::vector<double> t;        // [s]
  std::vector<double> x;        // true deviation, n per row
  std::vector<double> e;        // tracking error C x (position deviation [m]), ny per row
  std::vector<double> z;        // estimate (plant states then disturbance states), nz per row
  std::vector<double> command;  // firmware command c_k, nu per row
  std::vector<double> u;        // applied acceleration over [t_k, t_k+1) (0 in the last row), nu per row
  std::vector<double> y;        // measurement as given to the firmware, ny per row (NaN if dropped)
  std::vector<std::uint8_t> valid, used, rejection, degraded;
  std::vector<std::uint32_t> saturated;  // firmware saturation mask
  // Scenario::record_firmware_io (golden traces, docs/trace-format.md): what the firmware was given and
  // answered, exactly, one entry per step.
  struct FirmwareIo {
    std::vector<double> y;              // ny per row: the delivered bits, also when flagged invalid
    std::vector<std::uint8_t> valid;    // the flag delivered with it
    std::vector<double> command;        // nu per row: what step_si returned
    std::vector<std::uint32_t> status;  // fw::status_word
    fw::StepCounters counters{};        // after the last step
  } io;
};

struct Metrics {
  double terminal_error_m = 0.0;          // |C x(t_N)|  (paper eq. 23: the arc ends at the target)
  double rms_error_m = 0.0;               // sqrt(1/T ∫ |C x|² dt)  (eq. 24, trapezoidal rule on the samples)
  double control_energy = 0.0;            // ∫ uᵀu dt = Σ |u_k|² T  (eq. 25, exact for the held command) [m²/s³]
  std::optional<double> settling_time_s;  // docs/hostsim.md; empty: never settles
  double steady_state_error_m = 0.0;      // max |C x| over the last 10 % of the horizon
  double peak_error_m = 0.0;              // max |C x|
};

/// The metrics of rows k = 0 .. rows−1 given one at a time (|e_k| = ‖e_k‖₂, t_k, u_k), without storing them:
///   terminal |e_{rows−1}|;  rms sqrt(Σ_{k≥1} T/2 (|e_{k−1}|² + |e_k|²) / (T (rows−1))) (|e_0| for one row);
///   energy Σ_{k<rows−1} |u_k|² T;  peak max_k |e_k|;  steady state max over the last max(1, rows/10) rows;
///   settling t_j for the first j after which every |e_k| ≤ 0.02 peak, only if the last row is within.
/// Maxima are std::max_element's (a NaN counts only as the first element; a NaN row never settles).
/// The settling candidates (rows above 2 % of the peak so far that no later row equals or exceeds) are
/// kept on a stack: O(1) memory for a decaying or a growing error. compute_metrics is this on a trace.
class MetricsAccumulator {
 public:
  /// Preconditions: rows >= 0 (the number of add calls), T > 0 [s].
  MetricsAccumulator(long rows, double sample_time_s);
  /// Row k (in order): its time [s], the tracking error (p entries), the applied command (nu entries).
  void add(double t_s, const double* e, std::size_t p, const double* u, std::size_t nu);
  /// After all rows.
  Metrics result() const;

 private:
  struct Candidate {
    double error = 0.0;
    long row = 0;
    double t_next_s = 0.0;  // time of the row after it
  };
  long rows_ = 0, k_ = 0, tail_start_ = 0;
  double T_ = 0.0;
  double first_t_s_ = 0.0, first_error_ = 0.0, previous_error_ = 0.0;
  double integral_ = 0.0, energy_ = 0.0, peak_ = 0.0, steady_ = 0.0;
  std::vector<Candidate> candidates_;  // errors strictly decreasing
  std::optional<Candidate> last_nan_;  // the last NaN row
};

/// Computes the metrics of a trace with sample time T (MetricsAccumulator over its rows).
Metrics compute_metrics(const Trace& trace, double sample_time_s);

struct MethodResult {
  Method method = Method::open_loop;
  mission::Arithmetic arithmetic = mission::Arithmetic::float64;
  Trace trace;
  Metrics metrics;
  astro::Dopri5Stats integrator;
  std::uint32_t measurements_used = 0, rejected = 0, saturated_steps = 0;
  fw::StepCounters firmware_counters{};  // the firmware's own after the last step (all 0 for open-loop)
  long samples = 0;                      // flown (the trace holds fewer rows with Scenario::trace_every > 1)
  // Physical Encke truths flown to guidance.time_of_flight: |r_true − target| there [m] (the landing miss).
  std::optional<double> landing_miss_m;
  std::string gains_source;  // where the firmware step came from, and its tables' SHA-256
};

/// Progress callback: fraction done in [0, 1].
using Progress = std::function<void(double)>;

/// Designs the method's gains (gaingen::design on a mission copy) and flies them with the firmware step
/// compiled from their generated tables (firmware_module.hpp). Throws control::InfeasibleError /
/// placement::PlacementError when the design does not exist, Unsupported for what the firmware or hostsim
/// cannot fly (q31 for another method than the mission's own, dimensions beyond hostsim's), CacheError
/// when the step cannot be compiled or cached.
MethodResult run_method(const Scenario& scenario, const mission::Mission& mission, Method method,
                        mission::Arithmetic arithmetic, const Progress& progress = {},
                        const ModuleOptions& options = {});

/// A method's gains designed and compiled once (on the nominal mission), to fly many dispersed scenarios
/// (Monte Carlo): run_method = fly_method(prepare_method). Throws as run_method.
struct MethodDesign;
struct PreparedMethod {
  Method method = Method::open_loop;
  std::shared_ptr<const MethodDesign> design;  // empty for open-loop
};
PreparedMethod prepare_method(const mission::Mission& mission, Method method, const ModuleOptions& options = {});

/// What the firmware was given and answered at step k (t_k = k T), for a caller that watches the signals of
/// runs it does not trace (range_proposal.hpp). The pointers are valid during the call only.
struct StepSignals {
  long k = 0;
  const double* y = nullptr;  // ny entries [SI], as delivered (also when `valid` is false): physical plants' raw one
  // The same measurement as the deviation from the guidance arc in the model frame (what the firmware's step scales:
  // its range); y itself for an explicit plant.
  const double* deviation = nullptr;
  Eigen::Index ny = 0;
  bool valid = false;               // the sensor's flag delivered with y
  const double* command = nullptr;  // c_k, nu entries [SI]: after the firmware's limits
  Eigen::Index nu = 0;
  const double* estimate = nullptr;  // after the step, nz entries [SI] (plant states, then disturbance states)
  Eigen::Index nz = 0;
  std::uint32_t status_word = 0;  // fw::status_word
};
using StepObserver = std::function<void(const StepSignals&)>;

/// `observer`, when set, is called after every firmware step (not for open-loop, which has none).
MethodResult fly_method(const Scenario& scenario, const PreparedMethod& prepared, mission::Arithmetic arithmetic,
                        const Progress& progress = {}, const StepObserver& observer = {});

/// The mission's own design, the one its generated tables (and so its firmware) implement: hinf when
/// controller.design = "hinf", else observer-lqr-dob with disturbance states, observer-lqr without.
Method own_method(const mission::Mission& mission);

/// The SHA-256 of the tables `gaingen design` emits for this mission (gaingen::tables_sha256): what its
/// firmware flies, matched by HIL. Throws as prepare_method.
std::string own_tables_sha256(const mission::Mission& mission);

}  // namespace srpctl::hostsim
