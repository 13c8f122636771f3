// gains.hpp (emit.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

#include "emit_parts.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/guidance_table.hpp"
#include "srpctl/gaingen/sha256.hpp"
#include "srpctl/gaingen/stored_tables.hpp"
#include "srpctl/gaingen/table_layout.hpp"

namespace srpctl::gaingen {

namespace {

// %a is exact for every double; a float is exactly a double, so its %a plus "f" is exact too.
std::string hex_double(double v) {
  if (std::isinf(v))
    return v > 0 ? "std::numeric_limits<double>::infinity()" : "-std::numeric_limits<double>::infinity()";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}
std::string hex_float(double v) {
  const float f = static_cast<float>(v);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%af", static_cast<double>(f));
  return buf;
}

enum class Kind { kDouble, kFloat, kQ };

}  // namespace

std::string c_string(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u >= 0x7F) {  // octal escapes: no UTF-8 or control byte reaches a C literal raw
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned>(u));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

namespace {

struct Emitter {
  std::ostringstream out;

  std::string literal(Kind kind, double v, int frac_bits = 0) const {
    switch (kind) {
      case Kind::kDouble:
        return hex_double(v);
      case Kind::kFloat:
        return hex_float(v);
      case Kind::kQ:
        break;
    }
    std::ostringstream s;
    s << "fw::Q<" << frac_bits << ">::from_raw(" << static_cast<long long>(v) << ")";
    return s.str();
  }

  void matrix(const char* name, Kind kind, const Eigen::MatrixXd& m, int frac_bits = 0) {
    out << "    /*" << name << "*/ {{";
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      out << (r == 0 ? "" : ",") << "\n        {{";
      for (Eigen::Index c = 0; c < m.cols(); ++c) out << (c == 0 ? "" : ", ") << literal(kind, m(r, c), frac_bits);
      out << "}}";
    }
    out << "}},\n";
  }

  // The step's own check of the tables (int64 headroom, limits), at compile time.
  void tables_check(const char* table) {
    out << "static_assert(decltype(fw::make_controller(" << table << "))::check_tables(" << table << "), \"" << table
        << ": the firmware step refuses these tables (int64 headroom or limits)\");\n";
  }

  void dimension_check(const char* table) {
    out << "static_assert(decltype(" << table << ")::kPlantStates == kPlantStates && decltype(" << table
        << ")::kDisturbanceStates == kDisturbanceStates && decltype(" << table << ")::kInputs == kInputs && decltype("
        << table << ")::kOutputs == kOutputs, \"" << table << ": dimensions\");\n";
  }

  void vector(const char* name, Kind kind, const Eigen::VectorXd& v, int frac_bits = 0) {
    out << "    /*" << name << "*/ {";
    for (Eigen::Index i = 0; i < v.size(); ++i) out << (i == 0 ? "" : ", ") << literal(kind, v(i), frac_bits);
    out << "},\n";
  }
};

// kGuidance (guidance_table.hpp, fw::GuidanceTable): the arc the firmware subtracts from its measurement; for a
// mission without one, an empty table (kHasGuidance false) so that programs compile alike for every mission.
void emit_guidance(std::ostringstream& out, const std::optional<OnboardGuidance>& g) {
  out << "\n// The guidance arc onboard (fw::GuidanceTable, srpctl/firmware/guidance.hpp): the firmware subtracts it "
         "from\n"
      << "// the raw measurement (fw::guided_step).\n";
  if (!g) {
    out << "inline constexpr bool kHasGuidance = false;\ninline constexpr fw::GuidanceTable<1> kGuidance{};\n";
    return;
  }
  const auto v3 = [](const fw::Vec<double, 3>& v) {
    return "{{" + hex_double(v[0]) + ", " + hex_double(v[1]) + ", " + hex_double(v[2]) + "}}";
  };
  out << "inline constexpr bool kHasGuidance = true;\n"
      << "// At most this far from the guidance arc at any sample [m] (gaingen's check, tolerance "
      << hex_double(kOnboardReferenceTolerance_m) << " m).\n"
      << "inline constexpr double kGuidanceDeviation_m = " << hex_double(g->max_deviation_m) << ";\n"
      << "inline constexpr fw::GuidanceTable<" << g->epochs.size() << "> kGuidance{\n"
      << "    /*mu_m3_s2*/ " << hex_double(g->mu_m3_s2) << ",\n"
      << "    /*sample_time_s*/ " << hex_double(g->sample_time_s) << ",\n"
      << "    /*samples_per_epoch*/ " << g->samples_per_epoch << "u,\n"
      << "    /*last_sample*/ " << g->last_sample << "u,\n"
      << "    /*dimension*/ " << g->dimension << "u,\n"
      << "    /*frame*/ "
      << (g->frame == fw::GuidanceFrame::kHill ? "fw::GuidanceFrame::kHill" : "fw::GuidanceFrame::kInertial") << ",\n"
      << "    /*epochs: r_N [m], v_N [m/s], a_N [m/s^2]*/ {\n";
  for (const fw::GuidanceEpoch& e : g->epochs)
    out << "        {" << v3(e.r_N) << ", " << v3(e.v_N) << ", " << v3(e.a_N) << "},\n";
  const fw::GuidanceRetarget& r = g->retarget;
  const char* branch = r.branch == fw::LambertBranch::kLow    ? "kLow"
                       : r.branch == fw::LambertBranch::kHigh ? "kHigh"
                                                              : "kNone";
  out << "    },\n    /*retarget: at_sample, time_of_flight_s, target_r_N [m], revolutions, branch, retrograde*/ {"
      << r.at_sample << "u, " << hex_double(r.time_of_flight_s) << ", " << v3(r.target_r_N) << ", " << r.revolutions
      << ", fw::LambertBranch::" << branch << ", " << (r.retrograde ? "true" : "false") << "}};\n";
}

}  // namespace

TablesSection tables_section(const EmitInput& in) {
  const Design& d = in.design;
  const mission::Mission& m = in.mission;
  const TableDimensions size = table_dimensions(d);
  const std::string dims = std::to_string(size.plant_states) + ", " + std::to_string(size.disturbance_states) + ", " +
                           std::to_string(size.inputs) + ", " + std::to_string(size.outputs);
  Emitter e;
  std::vector<std::string> lanes;
  // One aggregate initializer per arithmetic, member by member in fw::Gains order (stored_tables.hpp).
  const auto aggregate = [&e](const StoredTables& t, Kind kind) {
    for (const StoredField& f : t.fields) {
      const char* name = f.name.c_str();
      switch (f.kind) {
        case StoredField::Kind::kMatrix:
          e.matrix(name, kind, f.value, f.frac_bits);
          break;
        case StoredField::Kind::kVector:
          e.vector(name, kind, f.value.col(0), f.frac_bits);
          break;
        case StoredField::Kind::kBoundary:
          e.vector(name, Kind::kDouble, f.value.col(0));
          break;
        case StoredField::Kind::kFlag:
          e.out << "    /*" << name << "*/ " << (f.value(0, 0) != 0.0 ? "true" : "false") << ",\n";
          break;
        case StoredField::Kind::kCount:
          e.out << "    /*" << name << "*/ " << static_cast<std::uint32_t>(f.value(0, 0)) << "u,\n";
          break;
        case StoredField::Kind::kScalar:
          e.out << "    /*" << name << "*/ " << e.literal(kind, f.value(0, 0), f.frac_bits) << ",\n";
          break;
      }
    }
    e.out << "};\n";
  };

  // In fw::Arithmetic order whatever the mission file's order: the tables section (and its SHA-256) and
  // Lanes depend on which arithmetics are asked for, not on how they are listed.
  for (const mission::Arithmetic a : {mission::Arithmetic::float64, mission::Arithmetic::float32}) {
    if (std::find(m.firmware.arithmetics.begin(), m.firmware.arithmetics.end(), a) == m.firmware.arithmetics.end())
      continue;
    const bool is_double = a == mission::Arithmetic::float64;
    const char* type = is_double ? "double" : "float";
    const char* name = is_double ? "kDouble" : "kFloat";
    e.out << "\n// " << type << ": signals in SI units [m, m/s, m/s^2].\n"
          << "inline constexpr fw::Gains<fw::IeeeFormats<" << type << ">, " << dims << "> " << name << "{\n";
    aggregate(stored_tables(d, m, a), is_double ? Kind::kDouble : Kind::kFloat);
    e.dimension_check(name);
    e.tables_check(name);
    lanes.push_back(name);
  }

  if (in.quantized) {
    const QuantizedDesign& q = *in.quantized;
    e.out << "\n// q31: signals normalised by the declared [firmware] ranges, the estimate stored as Q"
          << kStateFracBits << ", measurements and commands as Q" << kMeasurementFracBits << " and Q"
          << kCommandFracBits << "; coefficient formats chosen by gaingen (design.json quantization.*).\n"
          << "struct Q31Formats {\n"
          << "  using State = fw::Q<" << kStateFracBits << ">;\n"
          << "  using Measurement = fw::Q<" << kMeasurementFracBits << ">;\n"
          << "  using Command = fw::Q<" << kCommandFracBits << ">;\n"
          << "  using PhiMinusI = fw::Q<" << q.phi_minus_i.frac_bits << ">;\n"
          << "  using Gamma = fw::Q<" << q.gamma.frac_bits << ">;\n"
          << "  using C = fw::Q<" << q.c.frac_bits << ">;\n"
          << "  using L = fw::Q<" << q.l.frac_bits << ">;\n"
          << "  using K = fw::Q<" << q.k.frac_bits << ">;\n"
          << "  using Init = fw::Q<" << q.init.frac_bits << ">;\n"
          << "  using NormWeight = fw::Q<" << kCommandFracBits << ">;\n};\n\n"
          << "inline constexpr fw::Gains<Q31Formats, " << dims << "> kQ31{\n";
    aggregate(stored_tables(d, m, mission::Arithmetic::q31, &q), Kind::kQ);
    e.dimension_check("kQ31");
    e.tables_check("kQ31");
    lanes.push_back("kQ31");
    e.out << "// Spectral radius of the loop with the quantized tables.\n"
          << "inline constexpr double kQ31ClosedLoopSpectralRadius = " << hex_double(q.loop_spectral_radius) << ";\n"
          << "static_assert(kQ31ClosedLoopSpectralRadius < 1.0, \"the quantized loop must be stable\");\n";
  }
  emit_guidance(e.out, onboard_guidance(m));
  std::string text = e.out.str();
  std::string sha = sha256_hex(text);
  return TablesSection{std::move(text), std::move(lanes), std::move(sha)};
}

std::string tables_sha256(const EmitInput& in) { return tables_section(in).sha256; }

std::string emit_header(const EmitInput& in) { return emit_header(in, tables_section(in)); }

std::string emit_header(const EmitInput& in, const TablesSection& tables) {
  const Design& d = in.design;
  const mission::Mission& m = in.mission;
  const TableDimensions t = table_dimensions(d);
  const Eigen::Index n = t.plant_states, nz = t.states, nd = t.disturbance_states, nu = t.inputs, ny = t.outputs;
  const std::string ns = in.identifier.empty() ? identifier(m.mission.name) : in.identifier;
  const std::string& sha = tables.sha256;

  Emitter e;
  e.out << "// DO NOT EDIT: generated by gaingen " << kGeneratorVersion << " from " << in.mission_file_name << "\n"
        << "// mission sha256 " << in.mission_sha256 << "\n";
  std::string set_options;
  for (const std::string& o : in.mission_overrides) {
    e.out << "// overridden: --set " << o << "\n";
    set_options += " --set '" + o + "'";
  }
  e.out << "// tables sha256 " << sha << "\n"
        << "// Regenerate with: gaingen design " << in.mission_file_name << set_options << " --out <dir>\n"
        << "// Controller " << d.controller_design << ", observer " << mission::to_string(m.observer.design)
        << (d.observer.disturbance ? " with disturbance states" : "") << ", current form, sample time "
        << d.sample_time_s << " s.\n";
  if (d.hinf) {
    e.out << "// H-infinity: K is the discrete game's gain at gamma = " << hex_double(d.hinf->gamma_discrete)
          << " (discrete gamma_min " << hex_double(d.hinf->gamma_min_discrete) << ", continuous gamma_min "
          << hex_double(d.hinf->gamma_min) << ").\n";
  }
  e.out << "#pragma once\n\n#include <cstddef>\n#include <limits>\n\n#include \"srpctl/firmware/controller.hpp\"\n"
        << "#include \"srpctl/firmware/guidance.hpp\"\n#include \"srpctl/firmware/lanes.hpp\"\n#include "
           "\"srpctl/version.hpp\"\n\n"
        << "// Tables and step are one major version: another major version's firmware may read them otherwise.\n"
        << "static_assert(SRPCTL_VERSION_MAJOR == " << SRPCTL_VERSION_MAJOR << ", \"generated by gaingen "
        << kGeneratorVersion << " for srpctl " << SRPCTL_VERSION_MAJOR
        << ".x, compiled against srpctl \" SRPCTL_VERSION_STRING \": regenerate it\");\n\n"
        << "namespace srpctl::gains::" << ns << " {\n\nnamespace fw = srpctl::fw;\n\n"
        << "inline constexpr char kMissionName[] = " << c_string(m.mission.name) << ";\n"
        << "inline constexpr char kGenerator[] = \"gaingen " << kGeneratorVersion << "\";\n"
        << "inline constexpr std::size_t kPlantStates = " << n << ";\n"
        << "inline constexpr std::size_t kDisturbanceStates = " << nd << ";\n"
        << "inline constexpr std::size_t kInputs = " << nu << ";\n"
        << "inline constexpr std::size_t kOutputs = " << ny << ";\n"
        << "inline constexpr double kSampleTime_s = " << hex_double(d.sample_time_s) << ";\n"
        << "// Spectral radius of the discrete closed loop (regulator and observer), double-precision design.\n"
        << "inline constexpr double kClosedLoopSpectralRadius = " << hex_double(d.loop_spectral_radius) << ";\n"
        << "static_assert(kClosedLoopSpectralRadius < 1.0, \"the designed loop must be stable\");\n"
        << "// SHA-256 of the tables section below (from here to Lanes): what this firmware flies. HIL peers report\n"
        << "// it and hostsim matches on it (a comment, a seed or a Monte Carlo sigma of the mission file does not\n"
        << "// change it).\n"
        << "inline constexpr char kTablesSha256[] = \"" << sha << "\";\n";
  e.out << tables.text;
  e.out << "\n// The emitted arithmetics, one controller each in programs that serve them all (fw::Lanes).\nusing "
           "Lanes = fw::Lanes<";
  for (std::size_t i = 0; i < tables.lanes.size(); ++i) e.out << (i == 0 ? "" : ", ") << tables.lanes[i];
  e.out << ">;\n";
  // SI per stored unit of each estimate component, per arithmetic (fw::Arithmetic's order; a lane the mission does
  // not emit has ones): telemetry of the estimate (the SRP disturbance among it) in SI, z_SI = to_double(z) * unit,
  // and the guidance's retargeting. IEEE tables are in SI; q31 stores the normalised z_s = S^-1 z (a Q29 number), so
  // its unit is the declared range S.
  e.out
      << "// SI per stored unit of each estimate component, by fw::Arithmetic (double, float, q31): z_SI = z * unit.\n"
      << "inline constexpr fw::Vec<double, " << nz << "> kEstimateUnits[fw::kArithmeticCount] = {";
  for (const char* lane : {"kDouble", "kFloat", "kQ31"}) {
    Eigen::VectorXd unit = Eigen::VectorXd::Ones(nz);
    if (std::string(lane) == "kQ31" && in.quantized) unit = in.quantized->state_range;
    e.out << (std::string(lane) == "kDouble" ? "" : ", ") << "{";
    for (Eigen::Index i = 0; i < nz; ++i) e.out << (i == 0 ? "" : ", ") << hex_double(unit(i));
    e.out << "}";
  }
  e.out << "};\n";
  e.out << "\n}  // namespace srpctl::gains::" << ns << "\n";
  return e.out.str();
}

std::string identifier(const std::string& name) {
  std::string id;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_';
    id.push_back(ok ? ch : '_');
  }
  if (id.empty() || (id[0] >= '0' && id[0] <= '9')) id.insert(id.begin(), 'm');
  return id;
}

}  // namespace srpctl::gaingen
