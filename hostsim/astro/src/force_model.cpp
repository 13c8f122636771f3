// The composed perturbing acceleration and its propagation (see force_model.hpp, docs/force-models.md).
#include "srpctl/astro/force_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "srpctl/astro/sun_moon.hpp"
#include "srpctl/astro/third_body.hpp"

namespace srpctl::astro {

namespace {

constexpr ForceKind kAllForces[] = {ForceKind::j2,  ForceKind::zonal, ForceKind::field, ForceKind::drag,
                                    ForceKind::sun, ForceKind::moon,  ForceKind::srp};
constexpr int kZonalDegree = 6;  // zonal: J2..J6

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

bool is_gravity(ForceKind k) { return k == ForceKind::j2 || k == ForceKind::zonal || k == ForceKind::field; }

void require(bool ok, const std::string& what) {
  if (!ok) throw AstroError("force model: " + what);
}

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

ForceParameter number(const char* key, double v) { return ForceParameter{key, v, "", false}; }
ForceParameter whole(const char* key, int v) { return ForceParameter{key, static_cast<double>(v), "", true}; }
ForceParameter text(const char* key, const std::string& v) { return ForceParameter{key, 0.0, v, false}; }

}  // namespace

const char* to_string(ForceKind kind) {
  switch (kind) {
    case ForceKind::j2:
      return "j2";
    case ForceKind::zonal:
      return "zonal";
    case ForceKind::field:
      return "field";
    case ForceKind::drag:
      return "drag";
    case ForceKind::sun:
      return "sun";
    case ForceKind::moon:
      return "moon";
    case ForceKind::srp:
      return "srp";
  }
  return "?";
}

std::vector<ForceKind> parse_force_list(const std::string& list) {
  std::vector<ForceKind> out;
  if (trim(list).empty()) return out;
  const std::string where = "forces \"" + list + "\": ";
  std::istringstream in(list + ",");  // so that a trailing comma leaves an empty last name
  std::string item;
  int gravity = -1;
  while (std::getline(in, item, ',')) {
    const std::string name = trim(item);
    if (name.empty())
      throw AstroError(where + "an empty name; expected a comma-separated list of " + std::string(kForceNames));
    const ForceKind* found =
        std::find_if(std::begin(kAllForces), std::end(kAllForces), [&](ForceKind k) { return name == to_string(k); });
    if (found == std::end(kAllForces))
      throw AstroError(where + "unknown force \"" + name + "\"; expected a comma-separated list of " +
                       std::string(kForceNames));
    if (std::find(out.begin(), out.end(), *found) != out.end())
      throw AstroError(where + "\"" + name + "\" is given twice; expected each force once");
    if (is_gravity(*found)) {
      if (gravity >= 0)
        throw AstroError(where + "\"" + std::string(to_string(out[static_cast<std::size_t>(gravity)])) + "\" and \"" +
                         name + "\" are both gravity fields; expected at most one of j2, zonal, field");
      gravity = static_cast<int>(out.size());
    }
    out.push_back(*found);
  }
  // A list ending in a comma: getline on "a,,"'s last field is empty and caught above; "a," leaves nothing more.
  if (trim(list).back() == ',')
    throw AstroError(where + "an empty name; expected a comma-separated list of " + std::string(kForceNames));
  return out;
}

ForceModel::ForceModel(const Epoch& epoch0, const ForceModelConfig& config)
    : epoch0_(epoch0), config_(config), gm_(config.gm_m3_s2) {
  const std::vector<ForceKind>& f = config.forces;
  if (uses(ForceKind::field))
    require(
        config.order >= 0 && config.order <= config.degree && config.degree >= 2 && config.degree <= kGravityMaxDegree,
        "field: degree " + std::to_string(config.degree) + ", order " + std::to_string(config.order) +
            "; expected 0 <= order <= degree, 2 <= degree <= " + std::to_string(kGravityMaxDegree));
  if (std::any_of(f.begin(), f.end(), is_gravity)) {
    int degree = 2, order = 0;
    if (uses(ForceKind::zonal)) degree = kZonalDegree;
    if (uses(ForceKind::field)) {
      degree = config.degree;
      order = config.order;
    }
    field_ = read_gravity_field(config.gravity_file, degree, order);
    gm_ = field_->gm_m3_s2;
    j2_ = zonal_j(*field_, 2);
  }
  require(std::isfinite(gm_) && gm_ > 0.0, "the central GM must be positive and finite");
  if (uses(ForceKind::drag)) {
    const DragBody& b = config.drag;
    require(std::isfinite(b.cd) && b.cd >= 0.0, "drag: C_D = " + number_text(b.cd) + "; expected C_D >= 0");
    require(std::isfinite(b.area_m2) && b.area_m2 >= 0.0,
            "drag: area = " + number_text(b.area_m2) + " m^2; expected A >= 0");
    require(std::isfinite(b.mass_kg) && b.mass_kg > 0.0,
            "drag: mass = " + number_text(b.mass_kg) + " kg; expected m > 0");
    require(config.harris_priester_exponent >= 2.0 && config.harris_priester_exponent <= 6.0,
            "drag: Harris-Priester exponent " + number_text(config.harris_priester_exponent) + "; expected 2..6");
    drag_floor_m_ = config.atmosphere == AtmosphereModel::harris_priester ? kHarrisPriesterFloor_m : 0.0;
  }
  if (uses(ForceKind::srp)) {
    const CannonballSrp& s = config.srp;
    require(std::isfinite(s.cr) && s.cr >= 1.0 && s.cr <= 2.0,
            "srp: C_r = " + number_text(s.cr) + "; expected 1 <= C_r <= 2 (1 absorbing, 2 mirror)");
    require(std::isfinite(s.area_m2) && s.area_m2 >= 0.0,
            "srp: area = " + number_text(s.area_m2) + " m^2; expected A >= 0");
    require(std::isfinite(s.mass_kg) && s.mass_kg > 0.0,
            "srp: mass = " + number_text(s.mass_kg) + " kg; expected m > 0");
    require(std::isfinite(config.solar_flux_W_m2) && config.solar_flux_W_m2 > 0.0,
            "srp: solar flux = " + number_text(config.solar_flux_W_m2) + " W/m^2; expected > 0");
  }
}

bool ForceModel::uses(ForceKind kind) const {
  return std::find(config_.forces.begin(), config_.forces.end(), kind) != config_.forces.end();
}

double ForceModel::check_reentry(double t_s, const Eigen::Vector3d& r_N) const {
  const double h = geodetic_height(r_N);
  if (h < 0.0) {
    std::ostringstream os;
    os << "re-entry: the orbit reaches the Earth's surface (geodetic height " << h / 1e3 << " km) at t = " << t_s
       << " s";
    throw ReentryError(os.str(), t_s, h);
  }
  if (uses(ForceKind::drag) && h < drag_floor_m_) {
    std::ostringstream os;
    os << "re-entry: the orbit reaches " << h / 1e3 << " km, below the " << to_string(config_.atmosphere)
       << " atmosphere's floor of " << drag_floor_m_ / 1e3 << " km, at t = " << t_s << " s";
    throw ReentryError(os.str(), t_s, h);
  }
  return h;
}

Eigen::Vector3d ForceModel::acceleration_N(double t_s, const CartesianState& x) const {
  const Eigen::Vector3d& r = x.r_N;
  const double h = check_reentry(t_s, r);
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  bool have_epoch = false;
  Epoch epoch;
  bool have_sun = false;
  Eigen::Vector3d sun = Eigen::Vector3d::Zero();
  const auto at = [&]() -> const Epoch& {
    if (!have_epoch) {
      epoch = epoch0_.plus_seconds(t_s);
      have_epoch = true;
    }
    return epoch;
  };
  const auto sun_N = [&]() -> const Eigen::Vector3d& {
    if (!have_sun) {
      sun = sun_position_N(at());
      have_sun = true;
    }
    return sun;
  };
  for (const ForceKind k : config_.forces) {
    switch (k) {
      // The zonal terms are symmetric about the pole of date, not about N's z (0.13° apart in 2024: 2.6e-5 m/s² of
      // J2 at 500 km), so every gravity term is evaluated in F.
      case ForceKind::j2: {
        const Eigen::Matrix3d R_FN = rotation_N_to_F(at());
        a += R_FN.transpose() * j2_acceleration(gm_, field_->radius_m, j2_, R_FN * r);
        break;
      }
      case ForceKind::zonal: {
        const Eigen::Matrix3d R_FN = rotation_N_to_F(at());
        a += R_FN.transpose() * gravity_acceleration(*field_, R_FN * r, kZonalDegree, 0, GravityTerms::non_central);
        break;
      }
      case ForceKind::field: {
        const Eigen::Matrix3d R_FN = rotation_N_to_F(at());
        a += R_FN.transpose() *
             gravity_acceleration(*field_, R_FN * r, config_.degree, config_.order, GravityTerms::non_central);
        break;
      }
      case ForceKind::drag: {
        const double rho = config_.atmosphere == AtmosphereModel::exponential
                               ? exponential_density(h)
                               : harris_priester_density(r, sun_N(), config_.harris_priester_exponent);
        a += drag_acceleration(rho, config_.drag, r, x.v_N);
        break;
      }
      case ForceKind::sun:
        a += third_body_acceleration(kMuSun, r, sun_N());
        break;
      case ForceKind::moon:
        a += third_body_acceleration(kMuMoon, r, moon_position_N(at()));
        break;
      case ForceKind::srp: {
        double nu = illumination(config_.shadow, r, sun_N());
        if (nu > 0.0 && config_.moon_shadow)
          nu *= illumination(config_.shadow, r, sun_N(), Occultor{moon_position_N(at()), kMoonRadius});
        if (nu > 0.0) {
          const Eigen::Vector3d to_sun = sun_N() - r;
          const double d = to_sun.norm();
          a += nu * cannonball_acceleration(config_.srp, to_sun / d,
                                            solar_radiation_pressure(d) * (config_.solar_flux_W_m2 / kSolarFlux1AU));
        }
        break;
      }
    }
  }
  return a;
}

PerturbingAcceleration ForceModel::perturbing_acceleration() const {
  return [this](double t, const CartesianState& x) { return acceleration_N(t, x); };
}

std::vector<ForceDescription> ForceModel::describe() const {
  std::vector<ForceDescription> out;
  for (const ForceKind k : config_.forces) {
    ForceDescription d{to_string(k), {}};
    switch (k) {
      case ForceKind::j2:
        d.parameters = {text("file", config_.gravity_file), number("j2", j2_), number("radius_m", field_->radius_m),
                        number("gm_m3_s2", gm_)};
        break;
      case ForceKind::zonal:
        d.parameters = {text("file", config_.gravity_file), whole("degree", kZonalDegree), whole("order", 0)};
        for (int n = 2; n <= kZonalDegree; ++n) {
          static const char* const names[] = {"", "", "j2", "j3", "j4", "j5", "j6"};
          d.parameters.push_back(number(names[n], zonal_j(*field_, n)));
        }
        break;
      case ForceKind::field:
        d.parameters = {text("file", config_.gravity_file), whole("degree", config_.degree),
                        whole("order", config_.order), text("terms", "non_central (n >= 2)")};
        break;
      case ForceKind::drag:
        d.parameters = {text("atmosphere", to_string(config_.atmosphere)), number("cd", config_.drag.cd),
                        number("area_m2", config_.drag.area_m2), number("mass_kg", config_.drag.mass_kg)};
        if (config_.atmosphere == AtmosphereModel::harris_priester)
          d.parameters.push_back(number("harris_priester_exponent", config_.harris_priester_exponent));
        break;
      case ForceKind::sun:
        d.parameters = {number("mu_m3_s2", kMuSun), text("ephemeris", "Montenbruck & Gill 3.3.2")};
        break;
      case ForceKind::moon:
        d.parameters = {number("mu_m3_s2", kMuMoon), text("ephemeris", "Montenbruck & Gill 3.3.2")};
        break;
      case ForceKind::srp:
        d.parameters = {text("model", "cannonball"),
                        number("cr", config_.srp.cr),
                        number("area_m2", config_.srp.area_m2),
                        number("mass_kg", config_.srp.mass_kg),
                        number("solar_flux_W_m2", config_.solar_flux_W_m2),
                        text("shadow", to_string(config_.shadow)),
                        text("occulting", config_.moon_shadow ? "earth, moon" : "earth")};
        break;
    }
    out.push_back(d);
  }
  return out;
}

namespace {

// The osculating period [s], or |r|/|v| for an unbound orbit.
double time_scale(double mu, const CartesianState& x) {
  const double alpha = 2.0 / x.r_N.norm() - x.v_N.squaredNorm() / mu;  // 1/a
  if (alpha > 0.0) return 2.0 * M_PI / (std::sqrt(mu) * alpha * std::sqrt(alpha));
  return x.r_N.norm() / x.v_N.norm();
}

}  // namespace

CartesianState propagate_force_model(const ForceModel& model, const CartesianState& x_t0, double t0, double t1,
                                     const PropagationOptions& options, PropagationStats* stats) {
  if (!(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1)) throw AstroError("propagate: expected finite t0 <= t1");
  if (!(options.segment_fraction_of_period > 0.0) || !(options.max_step_fraction_of_period > 0.0))
    throw AstroError("propagate: the segment and step fractions must be positive");
  const double mu = model.central_gm_m3_s2();
  const PerturbingAcceleration a_p = model.perturbing_acceleration();
  PropagationStats s;
  CartesianState x = x_t0;
  model.check_reentry(t0, x.r_N);  // the initial state
  double t = t0;
  while (t < t1) {
    const double scale = time_scale(mu, x);
    const double t_end = std::min(t1, t + options.segment_fraction_of_period * scale);
    Dopri5Options o = options.integrator;
    // The step bound a little longer than an integer fraction of the segment, so that the segment's last step is
    // not left with a rounding-error remainder (which integrate_dopri5 would take as a step-size underflow).
    const double length = t_end - t;
    const double pieces = std::ceil(length / (options.max_step_fraction_of_period * scale));
    o.max_step = std::min(o.max_step, 1.001 * length / pieces);
    if (!(o.initial_step > 0.0)) o.initial_step = o.max_step;
    const EnckeResult r = integrate_encke(mu, x, t, CartesianState{}, t, t_end, a_p, o);
    x = r.state_N;
    t = t_end;
    s.steps += r.stats.accepted;
    s.rejected += r.stats.rejected;
    s.evaluations += r.stats.evaluations;
    ++s.segments;
  }
  if (stats != nullptr) *stats = s;
  return x;
}

}  // namespace srpctl::astro
