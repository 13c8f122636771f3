// The guidance arc of a mission (guidance_arc.hpp).
#include "srpctl/mission/guidance_arc.hpp"

#include <cmath>
#include <deque>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>

#include "srpctl/astro/differential_correction.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/lambert.hpp"
#include "srpctl/astro/time.hpp"

namespace srpctl::mission {
namespace {

Eigen::Vector3d to3(const Eigen::VectorXd& v) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out.head(v.size()) = v;
  return out;
}

astro::LambertSolution pick(const std::vector<astro::LambertSolution>& all, const GuidanceSection& g) {
  for (const auto& s : all) {
    if (s.revs != g.revolutions) continue;
    if (g.revolutions == 0) return s;
    const auto want = g.branch == LambertBranch::low ? astro::LambertBranch::low : astro::LambertBranch::high;
    if (s.branch == want) return s;
  }
  throw astro::LambertError("no Lambert solution with " + std::to_string(g.revolutions) + " revolutions");
}

astro::ShadowModel shadow_model(ShadowModel m) {
  switch (m) {
    case ShadowModel::none:
      return astro::ShadowModel::none;
    case ShadowModel::cylindrical:
      return astro::ShadowModel::cylindrical;
    case ShadowModel::conical:
      return astro::ShadowModel::conical;
  }
  return astro::ShadowModel::none;
}

}  // namespace

ErrorKind no_reference_arc_error(std::string_view where, std::string suffix) {
  return {is_a<astro::LambertError>, ExitStatus::bad_input, error_prefix(where, "guidance: no reference arc: "),
          std::move(suffix)};
}

ErrorKind forces_error(std::string_view file) {
  return {is_a<ForcesError>, ExitStatus::bad_input, error_prefix(file, "forces: ")};
}

ErrorKind reentry_error(std::string_view file) {
  return {is_a<astro::ReentryError>, ExitStatus::other, error_prefix(file, "truth: ")};
}

astro::ForceKind astro_force(ForceName name) {
  switch (name) {
    case ForceName::j2:
      return astro::ForceKind::j2;
    case ForceName::zonal:
      return astro::ForceKind::zonal;
    case ForceName::field:
      return astro::ForceKind::field;
    case ForceName::drag:
      return astro::ForceKind::drag;
    case ForceName::sun:
      return astro::ForceKind::sun;
    case ForceName::moon:
      return astro::ForceKind::moon;
    case ForceName::srp:
      break;
  }
  return astro::ForceKind::srp;
}

std::shared_ptr<const astro::ForceModel> force_model(const Mission& m) {
  const ForcesSection& f = *m.forces;
  astro::ForceModelConfig c;
  for (const ForceName name : f.models) c.forces.push_back(astro_force(name));
  c.gm_m3_s2 = m.mission.mu_m3_s2;
  c.gravity_file = f.gravity_file.string();
  c.degree = f.degree;
  c.order = f.order;
  c.drag = {f.drag_coefficient, f.drag_area_m2, f.mass_kg};
  c.atmosphere = f.atmosphere == AtmosphereName::exponential ? astro::AtmosphereModel::exponential
                                                             : astro::AtmosphereModel::harris_priester;
  c.harris_priester_exponent = f.harris_priester_exponent;
  if (m.srp) {
    c.srp = {m.srp->cr, m.srp->area_m2, m.srp->mass_kg};
    c.shadow = shadow_model(m.srp->shadow);
    c.solar_flux_W_m2 = m.srp->solar_flux_W_m2;
    c.moon_shadow = f.moon_shadow;
  }
  if (f.uses_gravity_file() && f.gravity_file.empty())
    throw ForcesError("gravity_file: none given (gaingen and hostsim use the shipped GGM03S when the key is absent)");
  try {
    return std::make_shared<const astro::ForceModel>(astro::Epoch::parse(*m.mission.epoch_utc), c);
  } catch (const astro::AstroError& e) {
    throw ForcesError(e.what());
  }
}

long horizon_samples(const Mission& m) { return std::lround(m.scenario.horizon_s / m.controller.sample_time_s); }

namespace {

GuidanceArc compute_guidance_arc(const Mission& m, const astro::ForceModel* forces, long samples) {
  const GuidanceSection& g = *m.guidance;
  const double mu = m.mission.mu_m3_s2;
  const Eigen::Vector3d r1 = to3(m.scenario.meco_position_m);
  const Eigen::Vector3d r2 = to3(g.target_position_m);
  GuidanceArc arc;
  arc.x0_N.r_N = r1;
  arc.x0_N.v_N = pick(astro::solve_lambert(mu, r1, r2, g.time_of_flight_s, g.revolutions, g.retrograde), g).v1;
  if (forces == nullptr) return arc;
  // Errors of the correction are the forces' (ForcesError, exit status 2); a re-entry stays a ReentryError.
  const Eigen::Vector3d lambert_v1 = arc.x0_N.v_N;
  astro::DifferentialCorrectionOptions options;
  arc.check.checked = true;
  if (g.reference == GuidanceReference::kepler) {
    const astro::CartesianState end =
        astro::propagate_force_model(*forces, arc.x0_N, 0.0, g.time_of_flight_s, options.propagation);
    arc.check.open_loop_miss_m = arc.check.reference_miss_m = (end.r_N - r2).norm();
    return arc;
  }
  astro::DifferentialCorrectionResult c;
  try {
    c = astro::correct_transfer_velocity(*forces, r1, lambert_v1, r2, 0.0, g.time_of_flight_s, options);
  } catch (const astro::DifferentialCorrectionError& e) {
    throw ForcesError(std::string("guidance.reference = \"corrected\": ") + e.what());
  }
  arc.check.open_loop_miss_m = c.open_loop_miss_m;
  arc.check.reference_miss_m = c.miss_m;
  arc.check.correction_m_s = (c.v1_N - lambert_v1).norm();
  arc.check.iterations = c.iterations;
  arc.x0_N.v_N = c.v1_N;
  const double T = m.controller.sample_time_s;
  const std::vector<astro::CartesianState> sampled =
      astro::sample_reference_arc(*forces, arc.x0_N, 0.0, T, static_cast<int>(samples), options.propagation);
  auto offset = std::make_shared<std::vector<astro::Vector6d>>(sampled.size());
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    const astro::CartesianState kepler = astro::propagate_kepler(mu, arc.x0_N, static_cast<double>(k) * T);
    (*offset)[k] << sampled[k].r_N - kepler.r_N, sampled[k].v_N - kepler.v_N;
  }
  arc.offset = std::move(offset);
  return arc;
}

}  // namespace

namespace {

// Every input compute_guidance_arc and force_model read, exactly (hexadecimal doubles): the key of the memo.
std::string arc_key(const Mission& m, bool forces, long samples) {
  std::ostringstream k;
  k << std::hexfloat;
  const auto vec = [&](const Eigen::VectorXd& v) {
    k << v.size();
    for (Eigen::Index i = 0; i < v.size(); ++i) k << ' ' << v(i);
    k << ';';
  };
  const GuidanceSection& g = *m.guidance;
  k << m.mission.mu_m3_s2 << ';' << m.controller.sample_time_s << ';' << samples << ';';
  vec(m.scenario.meco_position_m);
  vec(g.target_position_m);
  k << g.time_of_flight_s << ';' << g.revolutions << ';' << g.retrograde << ';' << static_cast<int>(g.branch) << ';'
    << static_cast<int>(g.reference) << ';' << forces << ';';
  if (forces && m.forces) {
    const ForcesSection& f = *m.forces;
    for (const ForceName n : f.models) k << static_cast<int>(n) << ',';
    k << ';' << f.gravity_file.string() << ';' << f.degree << ';' << f.order << ';' << static_cast<int>(f.atmosphere)
      << ';' << f.harris_priester_exponent << ';' << f.drag_coefficient << ';' << f.drag_area_m2 << ';' << f.mass_kg
      << ';' << f.moon_shadow << ';' << m.mission.epoch_utc.value_or("") << ';';
    if (m.srp)
      k << m.srp->cr << ';' << m.srp->area_m2 << ';' << m.srp->mass_kg << ';' << static_cast<int>(m.srp->shadow) << ';'
        << m.srp->solar_flux_W_m2 << ';';
  }
  return k.str();
}

}  // namespace

GuidanceArc guidance_arc(const Mission& m, const astro::ForceModel* forces, long samples) {
  // A tool asks for the same arc several times (hostsim: the truth, then each method's emitted tables, which carry
  // the onboard table); the correction under the forces costs a fraction of a second, so the last few are kept.
  static std::mutex mutex;
  static std::deque<std::pair<std::string, GuidanceArc>> memo;
  const std::string key = arc_key(m, forces != nullptr, samples);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, arc] : memo)
      if (k == key) return arc;
  }
  GuidanceArc arc = compute_guidance_arc(m, forces, samples);
  const std::lock_guard<std::mutex> lock(mutex);
  memo.emplace_back(key, arc);
  if (memo.size() > 4) memo.pop_front();
  return arc;
}

astro::CartesianState guidance_state(const GuidanceArc& arc, double mu_m3_s2, double sample_time_s, long k) {
  astro::CartesianState x = astro::propagate_kepler(mu_m3_s2, arc.x0_N, static_cast<double>(k) * sample_time_s);
  if (arc.offset) {
    const astro::Vector6d& d = (*arc.offset)[static_cast<std::size_t>(k)];
    x.r_N += d.head<3>();
    x.v_N += d.tail<3>();
  }
  return x;
}

}  // namespace srpctl::mission
