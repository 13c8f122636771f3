// The onboard guidance table (guidance_table.hpp).
#include "srpctl/gaingen/guidance_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "srpctl/astro/kepler.hpp"
#include "srpctl/mission/guidance_arc.hpp"

namespace srpctl::gaingen {
namespace {

fw::Vec<double, 3> vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The table with epochs every `every` samples, checked at every sample against `arc`.
OnboardGuidance table_every(const OnboardGuidance& base, const std::vector<astro::CartesianState>& arc,
                            std::uint32_t every) {
  OnboardGuidance g = base;
  g.samples_per_epoch = every;
  g.epochs.clear();
  const std::uint32_t last = base.last_sample;
  for (std::uint32_t k = 0; k <= last; k += every) {
    fw::GuidanceEpoch e;
    e.r_N = vec3(arc[k].r_N);
    e.v_N = vec3(arc[k].v_N);
    const std::uint32_t next = std::min(last, k + every);
    if (next > k) {
      const double tau = static_cast<double>(next - k) * base.sample_time_s;
      const astro::CartesianState kepler = astro::propagate_kepler(base.mu_m3_s2, arc[k], tau);
      e.a_N = vec3(2.0 * (arc[next].r_N - kepler.r_N) / (tau * tau));
    }
    g.epochs.push_back(e);
    if (k > last - every) break;  // k + every would pass the last sample (or wrap)
  }
  return g;
}

// The worst |fw::reference_at − ρ| over the samples (the firmware's own evaluation of the table: what flies).
template <std::size_t Capacity>
double worst_deviation(const OnboardGuidance& g, const std::vector<astro::CartesianState>& arc) {
  const auto table = firmware_table<Capacity>(g);
  double worst = 0.0;
  for (std::uint32_t k = 0; k <= g.last_sample; ++k) {
    const fw::ArcSample<double> s = fw::reference_at(*table, k);
    if (s.status != fw::ArcStatus::kOk) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d r(s.x.r_N[0], s.x.r_N[1], s.x.r_N[2]);
    worst = std::max(worst, (r - arc[k].r_N).norm());
  }
  return worst;
}

}  // namespace

std::optional<OnboardGuidance> onboard_guidance(const mission::Mission& m) {
  if (m.plant.model == mission::PlantModel::explicit_matrices || !m.guidance) return std::nullopt;
  const long samples = mission::horizon_samples(m);
  const std::shared_ptr<const astro::ForceModel> forces = m.forces ? mission::force_model(m) : nullptr;
  const mission::GuidanceArc a = mission::guidance_arc(m, forces.get(), samples);
  OnboardGuidance base;
  base.mu_m3_s2 = m.mission.mu_m3_s2;
  base.sample_time_s = m.controller.sample_time_s;
  base.last_sample = static_cast<std::uint32_t>(samples);
  base.dimension = static_cast<std::uint32_t>(m.plant.dimension);
  base.frame = m.plant.model == mission::PlantModel::clohessy_wiltshire ? fw::GuidanceFrame::kHill
                                                                        : fw::GuidanceFrame::kInertial;
  if (const std::optional<double>& at = m.guidance->retarget_at_s) {
    const mission::GuidanceSection& gs = *m.guidance;
    fw::GuidanceRetarget& r = base.retarget;
    r.at_sample = static_cast<std::uint32_t>(std::max(1.0, std::round(*at / base.sample_time_s)));
    r.time_of_flight_s = gs.time_of_flight_s;
    for (Eigen::Index i = 0; i < gs.target_position_m.size(); ++i)
      r.target_r_N[static_cast<std::size_t>(i)] = gs.target_position_m(i);
    r.revolutions = gs.revolutions;
    r.branch = gs.revolutions == 0                        ? fw::LambertBranch::kNone
               : gs.branch == mission::LambertBranch::low ? fw::LambertBranch::kLow
                                                          : fw::LambertBranch::kHigh;
    r.retrograde = gs.retrograde;  // the loader keeps the sample within the horizon and before the arrival
  }
  if (!a.offset) {  // the two-body arc itself
    OnboardGuidance g = base;
    g.samples_per_epoch = base.last_sample + 1;  // every sample k <= last_sample in epoch 0
    fw::GuidanceEpoch e;
    e.r_N = vec3(a.x0_N.r_N);
    e.v_N = vec3(a.x0_N.v_N);
    g.epochs.push_back(e);
    return g;
  }
  std::vector<astro::CartesianState> arc;
  arc.reserve(static_cast<std::size_t>(samples) + 1);
  for (long k = 0; k <= samples; ++k) arc.push_back(mission::guidance_state(a, base.mu_m3_s2, base.sample_time_s, k));
  // Halve the epoch spacing until the table holds the tolerance (E = 1 reproduces every sample's position).
  constexpr std::size_t kCapacity = 1u << 16;  // epochs a table may have
  for (std::uint32_t every = std::max<std::uint32_t>(1, base.last_sample);; every /= 2) {
    OnboardGuidance g = table_every(base, arc, every);
    if (g.epochs.size() > kCapacity)
      throw mission::ForcesError("the onboard guidance table would need more than " + std::to_string(kCapacity) +
                                 " epochs to stay within " + std::to_string(kOnboardReferenceTolerance_m) +
                                 " m of the corrected arc (a shorter horizon or a longer sample time)");
    g.max_deviation_m = worst_deviation<kCapacity>(g, arc);
    if (g.max_deviation_m <= kOnboardReferenceTolerance_m || every == 1) return g;
  }
}

}  // namespace srpctl::gaingen
