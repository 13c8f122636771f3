// q31 from the compiled-in generated tables (q31_tables.hpp).
#include "q31_tables.hpp"

#include "fly.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/gains/explicit_example.hpp"
#include "srpctl/gains/leo_cubesat.hpp"
#include "srpctl/gains/paper.hpp"
#include "srpctl/gains/pil_saturation.hpp"
#include "srpctl/hostsim/gains_from_design.hpp"

namespace srpctl::hostsim::detail {
namespace {

template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
bool same_bits(const fw::Gains<Formats, NX, ND, NU, NY>& a, const fw::Gains<Formats, NX, ND, NU, NY>& b) {
  const auto eq = [](const auto& x, const auto& y) { return x == y; };
  return eq(a.phi_minus_i, b.phi_minus_i) && eq(a.gamma, b.gamma) && eq(a.minus_c, b.minus_c) && eq(a.l, b.l) && eq(a.minus_k, b.minus_k) &&
         eq(a.init, b.init) && eq(a.u_min, b.u_min) && eq(a.u_max, b.u_max) && eq(a.y_min, b.y_min) &&
         eq(a.y_max, b.y_max) && eq(a.innovation_gate, b.innovation_gate) && a.degraded_after == b.degraded_after &&
         eq(a.measurement_scale, b.measurement_scale) && eq(a.command_unit, b.command_unit);
}

template <typename GainsT>
void fly_table(const Scenario& s, const gaingen::Design& design, const GainsT& table, const char* name,
               MethodResult& out, const Progress& progress) {
  using F = typename GainsT::Fmt;
  constexpr std::size_t NX = GainsT::kPlantStates, ND = GainsT::kDisturbanceStates, NU = GainsT::kInputs,
                        NY = GainsT::kOutputs;
  const gaingen::QuantizedDesign q = gaingen::quantize(design, *s.mission);
  const GainsT runtime = gains_from_design<F, NX, ND, NU, NY>(design, *s.mission, &q);
  if (!same_bits(runtime, table))
    throw Unsupported(std::string("q31: the compiled-in tables of ") + name +
                      " differ from this run's design (gaingen changed since hostsim was built); rebuild hostsim");
  using Ctl = fw::ObserverController<F, NX, ND, NU, NY>;
  FirmwareStep<Ctl, NY, NU, NX + ND> step{Ctl(table), {}};
  for (std::size_t i = 0; i < NX + ND; ++i) step.estimate_unit[i] = q.state_range(static_cast<Eigen::Index>(i));
  fly(s, false, static_cast<Eigen::Index>(NX + ND), static_cast<Eigen::Index>(ND), step, out, progress);
  out.gains_source = std::string("compiled-in srpctl/gains/") + name + ".hpp kQ31";
}

struct Compiled {
  const char* name;
  const char* sha256;
};
constexpr Compiled kCompiled[] = {{"paper", SRPCTL_SHA256_PAPER},
                                  {"leo_cubesat", SRPCTL_SHA256_LEO_CUBESAT},
                                  {"explicit_example", SRPCTL_SHA256_EXPLICIT_EXAMPLE},
                                  {"pil_saturation", SRPCTL_SHA256_PIL_SATURATION}};

}  // namespace

Method own_method(const mission::Mission& m) {
  if (m.controller.design == mission::ControllerDesign::hinf) return Method::hinf;
  return m.observer.disturbance ? Method::observer_lqr_dob : Method::observer_lqr;
}

const char* compiled_q31_tables(const std::string& sha) {
  std::string known;
  for (const Compiled& c : kCompiled) known += std::string(known.empty() ? "" : ", ") + c.name;
  for (const Compiled& c : kCompiled)
    if (sha == c.sha256) return c.name;
  throw Unsupported("--arith q31: this mission file (sha256 " + sha + ") is not one whose q31 tables are compiled in (" +
                      known + "); the Q formats are compile-time types, so compile its tables in: add "
                      "srpctl_add_gains(TARGET srpctl_hostsim_sim MISSION <file> NAME <name>) and a kCompiled entry in "
                      "hostsim/sim/src/q31_tables.cpp, or run --arith double|float");
}

void fly_q31(const Scenario& s, const gaingen::Design& design, bool full_state, Method method,
             const std::string& sha, MethodResult& out, const Progress& progress) {
  const char* match = compiled_q31_tables(sha);
  const Method own = own_method(*s.mission);
  if (method != own || full_state)
    throw Unsupported(std::string("--arith q31: the compiled-in tables of ") + match + " are its own design, method " +
                      to_string(own) + "; method " + to_string(method) +
                      " has no q31 tables (run it with --arith double|float)");
  const std::string name = match;
  if (name == "paper") {
#ifdef SRPCTL_GAINS_PAPER_Q31
    return fly_table(s, design, gains::paper::kQ31, "paper", out, progress);
#endif
  } else if (name == "leo_cubesat") {
#ifdef SRPCTL_GAINS_LEO_CUBESAT_Q31
    return fly_table(s, design, gains::leo_cubesat::kQ31, "leo_cubesat", out, progress);
#endif
  } else if (name == "explicit_example") {
#ifdef SRPCTL_GAINS_EXPLICIT_EXAMPLE_Q31
    return fly_table(s, design, gains::explicit_example::kQ31, "explicit_example", out, progress);
#endif
  } else if (name == "pil_saturation") {  // tests/target/missions/pil-saturation.toml
#ifdef SRPCTL_GAINS_PIL_SATURATION_Q31
    return fly_table(s, design, gains::pil_saturation::kQ31, "pil_saturation", out, progress);
#endif
  }
  throw Unsupported("--arith q31: mission " + name + " emits no q31 tables (firmware.arithmetics lacks \"q31\")");
}

}  // namespace srpctl::hostsim::detail
