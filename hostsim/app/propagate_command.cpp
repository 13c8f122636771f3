// `hostsim propagate --r X,Y,Z --v X,Y,Z --epoch EPOCH --duration S --forces LIST ...` (propagate_command.hpp).
#include "propagate_command.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_input.hpp"
#include "runtime_paths.hpp"
#include "srpctl/astro/force_model.hpp"
#include "srpctl/astro/state.hpp"
#include "srpctl/astro/time.hpp"
#include "srpctl/mission/exit_status.hpp"

namespace {

namespace astro = srpctl::astro;
namespace ms = srpctl::mission;

constexpr const char* kPropagateCommand = "hostsim propagate";

double number_option(const char* option, const std::string& text, const char* what) {
  double v = 0.0;
  if (!parse_finite_number(text, v))
    throw CliBadInput(std::string(option) + " \"" + text + "\": expected a finite number: " + what);
  return v;
}

int integer_option(const char* option, const std::string& text, const char* what) {
  const double v = number_option(option, text, what);
  if (v != std::floor(v) || std::abs(v) > 1000.0)
    throw CliBadInput(std::string(option) + " \"" + text + "\": expected a whole number: " + what);
  return static_cast<int>(v);
}

// An option that belongs to some forces only: given without them is bad input (it would be silently ignored).
void only_with(const char* option, const std::string& text, bool used, const char* forces) {
  if (!text.empty() && !used)
    throw CliBadInput(std::string(option) + " \"" + text + "\" given, but " + forces +
                      " is not in --forces; expected it only with " + forces);
}

}  // namespace

CLI::App* add_propagate_command(CLI::App& app, PropagateCliOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "propagate", "propagate one orbit under the force models (two-body plus --forces); prints the final state JSON");
  cmd->add_option("--r", o.r, "initial position X,Y,Z in N (GCRF-aligned, J2000) [m]")->required();
  cmd->add_option("--v", o.v, "initial velocity X,Y,Z in N [m/s]")->required();
  cmd->add_option("--epoch", o.epoch, "UTC epoch of the initial state, ISO 8601: YYYY-MM-DDThh:mm:ss[.fff][Z]")
      ->required();
  cmd->add_option("--duration", o.duration, "seconds (TT) to propagate, >= 0")->required();
  cmd->add_option("--forces", o.forces,
                  "comma-separated perturbations: j2, zonal (J2..J6), field, drag, sun, moon, srp (default none: "
                  "two-body); at most one of j2, zonal, field");
  cmd->add_option("--gravity-file", o.gravity_file,
                  "spherical-harmonic coefficients (default: the installed GGM03S-degree20.txt)");
  cmd->add_option("--degree", o.degree, "field: degree N, 2..20 (default 20)");
  cmd->add_option("--order", o.order, "field: order M, 0..N (default N)");
  cmd->add_option("--cd", o.cd, "drag: drag coefficient C_D (default 2.2)");
  cmd->add_option("--area", o.area, "drag, srp: area [m^2] (required with them)");
  cmd->add_option("--mass", o.mass, "drag, srp: mass [kg] (required with them)");
  cmd->add_option("--cr", o.cr, "srp: radiation pressure coefficient C_r, 1..2 (default 1.5)");
  cmd->add_option("--atmosphere", o.atmosphere, "drag: harris-priester (default) or exponential");
  cmd->add_option("--shadow", o.shadow, "srp: conical (default) or cylindrical");
  return cmd;
}

int propagate_command(const PropagateCliOptions& o) {
  try {
    astro::CartesianState x0;
    x0.r_N = parse_vector3("--r", o.r, "the initial position in N [m]");
    x0.v_N = parse_vector3("--v", o.v, "the initial velocity in N [m/s]");
    astro::Epoch epoch0;
    try {
      epoch0 = astro::Epoch::parse(o.epoch);
    } catch (const astro::EpochError& e) {
      throw CliBadInput("--epoch \"" + o.epoch + "\": " + e.detail());
    }
    const double duration = number_option("--duration", o.duration, "the seconds to propagate, >= 0");
    if (duration < 0.0)
      throw CliBadInput("--duration \"" + o.duration + "\": negative; expected seconds >= 0 (forward only)");
    try {
      (void)epoch0.plus_seconds(duration);
    } catch (const astro::EpochError& e) {
      throw CliBadInput("--duration \"" + o.duration + "\": the end epoch " + e.detail());
    }

    astro::ForceModelConfig c;
    try {
      c.forces = astro::parse_force_list(o.forces);
    } catch (const astro::AstroError& e) {
      throw CliBadInput(std::string("--") + e.what());
    }
    const auto has = [&](astro::ForceKind k) {
      for (const astro::ForceKind f : c.forces)
        if (f == k) return true;
      return false;
    };
    const bool gravity = has(astro::ForceKind::j2) || has(astro::ForceKind::zonal) || has(astro::ForceKind::field);
    const bool drag = has(astro::ForceKind::drag), srp = has(astro::ForceKind::srp);
    only_with("--gravity-file", o.gravity_file, gravity, "j2, zonal or field");
    only_with("--degree", o.degree, has(astro::ForceKind::field), "field");
    only_with("--order", o.order, has(astro::ForceKind::field), "field");
    only_with("--cd", o.cd, drag, "drag");
    only_with("--atmosphere", o.atmosphere, drag, "drag");
    only_with("--area", o.area, drag || srp, "drag or srp");
    only_with("--mass", o.mass, drag || srp, "drag or srp");
    only_with("--cr", o.cr, srp, "srp");
    only_with("--shadow", o.shadow, srp, "srp");
    c.gravity_file = o.gravity_file.empty() ? shipped_gravity_file().string() : o.gravity_file;
    if (!o.degree.empty()) c.degree = integer_option("--degree", o.degree, "the field's degree, 2..20");
    c.order = o.order.empty() ? c.degree : integer_option("--order", o.order, "the field's order, 0..degree");
    if (drag || srp) {
      if (o.area.empty() || o.mass.empty())
        throw CliBadInput(std::string(drag ? "drag" : "srp") + " needs --area [m^2] and --mass [kg]");
      const double area = number_option("--area", o.area, "the area [m^2], >= 0");
      const double mass = number_option("--mass", o.mass, "the mass [kg], > 0");
      c.drag =
          astro::DragBody{o.cd.empty() ? 2.2 : number_option("--cd", o.cd, "the drag coefficient, >= 0"), area, mass};
      c.srp = astro::CannonballSrp{o.cr.empty() ? 1.5 : number_option("--cr", o.cr, "C_r, 1..2"), area, mass};
    }
    if (o.atmosphere == "exponential")
      c.atmosphere = astro::AtmosphereModel::exponential;
    else if (!o.atmosphere.empty() && o.atmosphere != "harris-priester")
      throw CliBadInput("--atmosphere \"" + o.atmosphere +
                        "\": unknown model; expected harris-priester or exponential");
    if (o.shadow == "cylindrical")
      c.shadow = astro::ShadowModel::cylindrical;
    else if (!o.shadow.empty() && o.shadow != "conical")
      throw CliBadInput("--shadow \"" + o.shadow + "\": unknown model; expected conical or cylindrical");

    astro::ForceModel model = [&] {
      try {
        return astro::ForceModel(epoch0, c);
      } catch (const astro::AstroError& e) {
        throw CliBadInput(e.what());
      }
    }();
    try {
      (void)model.check_reentry(0.0, x0.r_N);  // the initial state itself: bad input if below the surface or the floor
    } catch (const astro::ReentryError& e) {
      throw CliBadInput("--r \"" + o.r + "\": the initial position is below " +
                        (e.height_m() < 0.0 ? std::string("the Earth's surface") : "the atmosphere's floor") +
                        " (geodetic height " + std::to_string(e.height_m() / 1e3) + " km)");
    }

    astro::PropagationOptions popt;
    astro::PropagationStats stats;
    astro::CartesianState x1;
    try {
      x1 = astro::propagate_force_model(model, x0, 0.0, duration, popt, &stats);
    } catch (const astro::ReentryError& e) {
      throw astro::ReentryError(
          std::string(e.what()) + " (" + epoch0.plus_seconds(e.t_s()).to_iso8601(3) + "); no final state", e.t_s(),
          e.height_m());
    }
    if (!x1.r_N.allFinite() || !x1.v_N.allFinite())
      throw astro::AstroError("the propagation returned a non-finite state");

    nlohmann::ordered_json out;
    out["epoch_utc"] = epoch0.to_iso8601(6);
    out["end_epoch_utc"] = epoch0.plus_seconds(duration).to_iso8601(6);
    out["duration_s"] = duration;
    out["frame"] = "N (GCRF-aligned, mean equator and equinox J2000)";
    out["mu_m3_s2"] = model.central_gm_m3_s2();
    out["r_m"] = {x1.r_N.x(), x1.r_N.y(), x1.r_N.z()};
    out["v_m_s"] = {x1.v_N.x(), x1.v_N.y(), x1.v_N.z()};
    nlohmann::ordered_json forces = nlohmann::ordered_json::array();
    for (const astro::ForceDescription& d : model.describe()) {
      nlohmann::ordered_json f;
      f["name"] = d.name;
      for (const astro::ForceParameter& p : d.parameters) {
        if (p.integer)
          f[p.key] = static_cast<long>(p.number);
        else if (p.text.empty())
          f[p.key] = p.number;
        else
          f[p.key] = p.text;
      }
      forces.push_back(f);
    }
    out["forces"] = forces;
    out["integrator"] = {{"method", "Encke (rectified each quarter period), Dormand-Prince 5(4)"},
                         {"steps", stats.steps},
                         {"rejected", stats.rejected},
                         {"evaluations", stats.evaluations},
                         {"segments", stats.segments},
                         {"rtol", popt.integrator.rtol},
                         {"atol_m", popt.integrator.atol(0)},
                         {"atol_m_s", popt.integrator.atol(3)}};
    std::cout << out.dump(2) << "\n";
    return ms::exit_code(ms::ExitStatus::ok);
  } catch (...) {
    return ms::report_exception(
        kPropagateCommand, std::cerr,
        {{ms::is_a<CliBadInput>, ms::ExitStatus::bad_input, ms::error_prefix(kPropagateCommand)},
         {ms::is_a<astro::ReentryError>, ms::ExitStatus::other, ms::error_prefix(kPropagateCommand)}});
  }
}
