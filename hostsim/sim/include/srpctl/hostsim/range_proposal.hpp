// `hostsim ranges` (docs/hostsim.md, "Proposing fixed-point ranges"): the [firmware] signal ranges a mission's
// q31 firmware needs, proposed from double-precision runs of the mission's own design (own_method, the
// firmware in the loop as `hostsim run --method own --arith double` flies it).
//
// What each range bounds (gaingen/design/src/quantize.cpp: the signals are stored in units of their range):
//   state_error_range / position_error_range, velocity_error_range
//        the firmware's estimate x̂ of the plant states (the deviation from the reference), Q29 of the range;
//   output_error_range / position_error_range
//        the measurement y delivered to the firmware, Q30 of the range; a measurement beyond the declared
//        range is rejected (out of range) in every arithmetic, so the range must hold it;
//   command_range   the command c_k after the firmware's per-axis and norm limits, Q30 of the range (the
//        limit itself is stored in this unit: u_max = limit / range, at most 2^31 - 1 raw);
//   disturbance_range  the disturbance estimate d̂ (observer.disturbance), Q29 of the range.
// Physical plants have one position range for the position estimate and the measurement: it bounds both.
//
// For each signal and axis the largest magnitude seen over the samples k = 0 .. N of the runs is kept, with
// the run (the nominal one, or Monte Carlo run i) and the time t_k = k T where it was first reached; the
// measurement counts only where the sensor delivered it valid. Runs:
//   - the nominal mission (its sensor seed, no dispersion);
//   - with options.runs > 0 (the mission must have [montecarlo]), runs 0 .. runs-1 of a campaign with
//     options.seed, each dispersed as `hostsim montecarlo` disperses it (dispersion.hpp), on options.jobs
//     threads; every run keeps only its maxima (fly_method's StepObserver: no trace is stored). They are
//     folded in run order, the nominal first, a strictly larger value replacing, so the result does not
//     depend on the thread count. A run whose dispersion is outside the physical range (setup fails) or
//     whose signals stop being finite is counted as failed and left out.
// The evidence runs fly the mission with the measurement range check lifted (double's y_max is the declared
// output range): a declared range that is too small would otherwise reject the very measurements that
// show it. When every measurement is within the declared range the runs are exactly `hostsim run`'s.
//
// The proposal per axis: seen x margin (margin > 1; default 2: one bit of headroom against a run not seen,
// and gaingen chooses the tables' Q formats by powers of two, so a factor 2 is one bit), rounded up to two
// significant digits (round_up_2_significant). An axis whose signal stayed 0 in every run keeps the declared
// value, else takes the largest proposal of the key's other axes (else 1).
// The declared value of an axis `holds` when it is >= the largest magnitude seen in the nominal run (warnings)
// and in all runs (the fragment's comments). With the proposed ranges gaingen's quantize (quantize.hpp) is run
// on the mission's design: the tables' Q formats it picks, the quantized loop's spectral radius and the
// rounding bound on the command are reported, or why it refuses the ranges.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/hostsim/firmware_module.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

/// The largest magnitude of one signal component and where it was first reached.
struct SignalMaximum {
  double value = 0.0;  // [SI]
  long run = -1;       // -1: the nominal run; else the Monte Carlo run index
  double t_s = 0.0;
};

/// The maxima of the firmware's signals over one or more runs (components as in StepSignals).
struct SignalMaxima {
  std::vector<SignalMaximum> estimate;     // plant states of the estimate, nx entries
  std::vector<SignalMaximum> disturbance;  // disturbance states, nz - nx entries
  std::vector<SignalMaximum> measurement;  // ny entries (valid measurements only)
  std::vector<SignalMaximum> command;      // nu entries
  bool finite = true;                      // every value seen was finite
};

/// `into` takes each component of `other` that is strictly larger.
void fold_maxima(SignalMaxima& into, const SignalMaxima& other);

/// The firmware signals a range bounds, as SignalMaxima groups them.
enum class FirmwareSignal { estimate, disturbance, measurement, command };
/// "estimate", "disturbance estimate", "measurement", "command".
const char* to_string(FirmwareSignal signal);
/// The fractional bits of the signal's q31 format in units of its range (quantize.hpp): Q29 for the
/// estimate and the disturbance estimate, Q30 for the measurement and the command.
int q31_frac_bits(FirmwareSignal signal);
/// The group of `maxima` that holds the signal.
const std::vector<SignalMaximum>& components(const SignalMaxima& maxima, FirmwareSignal signal);

/// One run's maxima, watched step by step (a fly_method StepObserver): the estimate's first nx components
/// are the plant states, the rest the disturbance states; the measurement counts only when valid.
class MaximaWatch {
 public:
  MaximaWatch(Eigen::Index nx, long run, double sample_time_s) : nx_(nx), run_(run), T_(sample_time_s) {}
  void operator()(const StepSignals& signals);
  const SignalMaxima& maxima() const { return maxima_; }

 private:
  void update(SignalMaximum& m, double v, double t);
  Eigen::Index nx_;
  long run_;
  double T_;
  bool sized_ = false;
  SignalMaxima maxima_;
};

/// One axis of a [firmware] range key.
struct RangeAxis {
  std::string name;                  // "x", "vx", "1", ...
  std::vector<std::string> signals;  // what it bounds, e.g. {"estimate", "measurement"}
  SignalMaximum seen;                // the largest of those signals over all runs
  std::string seen_signal;           // which one it was
  SignalMaximum nominal;             // the largest in the nominal run
  std::string nominal_signal;        // which one it was
  std::optional<double> declared;    // the mission's current value
  double proposed = 0.0;
  std::string proposed_text;  // the proposal as written in the fragment (two significant digits)
};

struct RangeKey {
  std::string key;      // "position_error_range", ...
  std::string unit;     // "m", "m/s", "m/s^2", "model units"
  std::string meaning;  // what it bounds and the stored format (header comment)
  std::vector<RangeAxis> axes;
};

/// One component of the firmware's signals that a range axis bounds.
struct RangeSource {
  FirmwareSignal signal = FirmwareSignal::estimate;
  std::size_t index = 0;  // in its group (components)
};

/// A [firmware] range key of a mission and, per axis, the signal components it bounds: the one mapping
/// (header) that propose_ranges and the fixed-point check of q31 runs (fixed_point.hpp) share. The key's axes
/// carry their name, signals and declared value; nothing seen or proposed.
struct RangeBinding {
  RangeKey key;
  std::vector<std::vector<RangeSource>> sources;  // per axis
};

/// The range keys of the scenario's plant (position/velocity for physical plants, state/output for explicit
/// ones), command_range, and disturbance_range when nd > 0, with the declared values of `firmware`; ny
/// measured outputs, nu inputs, nd disturbance states.
std::vector<RangeBinding> range_bindings(const Scenario& scenario, const mission::FirmwareSection& firmware,
                                         std::size_t nd, std::size_t ny, std::size_t nu);

struct RangeOptions {
  double margin = 2.0;  // > 1
  long runs = 0;        // Monte Carlo runs (0: the nominal run only)
  std::uint64_t seed = 1;
  int jobs = 1;
  ModuleOptions module;
};

struct RangeProposal {
  Method method = Method::open_loop;  // the mission's own design
  double margin = 2.0;
  long samples = 0;  // per run (N + 1)
  double sample_time_s = 0.0;
  long runs = 0, failed_runs = 0;
  std::uint64_t seed = 0;
  SignalMaxima nominal, all;  // all: the nominal run and the campaign
  std::vector<RangeKey> keys;
  // gaingen's quantize with the proposed ranges (and with the declared ones, when the mission has them all).
  std::optional<gaingen::QuantizedDesign> proposed_tables, declared_tables;
  std::string proposed_tables_error;  // why quantize refused the proposed ranges (empty: it did not)
};

/// Throws std::invalid_argument, saying what is expected, for options out of their range: margin <= 1 or not
/// finite, runs outside 0 .. 10^7, runs > 0 without [montecarlo], jobs < 1.
void check_range_options(const mission::Mission& mission, const RangeOptions& options);

/// The mission's own design in double, the nominal run and, with options.runs > 0, the campaign. Throws
/// what check_range_options throws (first), std::runtime_error when the nominal run's signals are not finite,
/// and what prepare_method and build_scenario throw.
RangeProposal propose_ranges(const mission::Mission& mission, const RangeOptions& options);

/// v > 0 rounded up to two significant digits, as the shortest decimal text TOML reads as a float ("1.3e-05",
/// "0.13", "130.0"); the double it denotes is >= v.
std::string round_up_2_significant(double v);

/// The [firmware] section to paste into the mission: the declared keys other than the ranges unchanged, each
/// range key with comments naming the evidence (signal, run, time), the margin, the declared value and whether
/// it holds, and gaingen's table formats with the proposal. `title` names the mission file in the first line.
std::string range_fragment(const RangeProposal& proposal, const mission::Mission& mission, const std::string& title);

/// One line per axis whose declared range the nominal run exceeds: "KEY[AXIS]: declared D, the nominal run
/// reaches S (SIGNAL at t = T s)", and what that does in q31.
std::vector<std::string> exceeded_ranges(const RangeProposal& proposal);

}  // namespace srpctl::hostsim
