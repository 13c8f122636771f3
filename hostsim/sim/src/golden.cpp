// Sensor faults, the firmware's inputs and outputs recorded exactly, and golden traces (golden.hpp).
#include "srpctl/hostsim/golden.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "fly.hpp"
#include "srpctl/firmware/digest.hpp"
#include "srpctl/firmware/ieee_bits.hpp"
#include "srpctl/hostsim/sample_span.hpp"

namespace srpctl::hostsim {
namespace {

SensorFault parse_fault(const std::string& item) {
  const auto bad = [&item](const std::string& what) { return std::invalid_argument("\"" + item + "\": " + what); };
  const auto colon = item.find(':');
  if (colon == std::string::npos) throw bad("expected SPAN:KIND[@AXIS]");
  SensorFault f;
  try {
    const SampleSpan span = parse_sample_span(std::string_view(item).substr(0, colon));
    f.first = span.first;
    f.last = span.last;
  } catch (const std::invalid_argument& e) {
    throw bad(e.what());
  }
  std::string kind = item.substr(colon + 1);
  if (const auto at = kind.find('@'); at != std::string::npos) {
    const auto axis = parse_index(std::string_view(kind).substr(at + 1));
    if (!axis || *axis > 1000) throw bad("@AXIS is a measurement component index 0, 1, ...");
    f.axis = static_cast<int>(*axis);
    kind.resize(at);
  }
  const auto number = [&](const std::string& text) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, v);
    if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
      throw bad("expected a finite number [m] after '=' (nan and inf are kinds of their own)");
    return v;
  };
  if (kind == "nan") {
    f.kind = SensorFault::Kind::nan;
  } else if (kind == "inf") {
    f.kind = SensorFault::Kind::inf;
  } else if (kind == "-inf") {
    f.kind = SensorFault::Kind::minus_inf;
  } else if (kind == "drop") {
    if (f.axis >= 0) throw bad("drop clears the measurement's valid flag, which is not per axis: no @AXIS");
    f.kind = SensorFault::Kind::drop;
  } else if (kind.rfind("offset=", 0) == 0) {
    f.kind = SensorFault::Kind::offset;
    f.value_m = number(kind.substr(7));
  } else if (kind.rfind("set=", 0) == 0) {
    f.kind = SensorFault::Kind::set;
    f.value_m = number(kind.substr(4));
  } else {
    throw bad("unknown kind \"" + kind + "\"; expected nan, inf, -inf, drop, offset=V or set=V");
  }
  return f;
}

void append_hex(std::string& out, std::uint64_t v, int digits) {
  char buf[17];
  for (int i = digits - 1; i >= 0; --i) {
    buf[i] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  out.append(buf, static_cast<std::size_t>(digits));
}

}  // namespace

std::vector<SensorFault> parse_sensor_faults(const std::string& spec) {
  std::vector<SensorFault> faults;
  std::size_t start = 0;
  for (;;) {
    const auto comma = spec.find(',', start);
    const std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw std::invalid_argument("\"" + spec + "\": an empty fault; expected FAULT[,FAULT...]");
    faults.push_back(parse_fault(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return faults;
}

void check_sensor_faults(const std::vector<SensorFault>& faults, const Scenario& s) {
  for (const SensorFault& f : faults) {
    if (f.last > s.samples)
      throw std::invalid_argument("a fault at step " + std::to_string(f.last) + " is after the last step, " +
                                  std::to_string(s.samples) + "; expected steps 0 to " + std::to_string(s.samples));
    if (f.axis >= s.ny)
      throw std::invalid_argument("@" + std::to_string(f.axis) + ": the measurement has " + std::to_string(s.ny) +
                                  " components; expected an axis from 0 to " + std::to_string(s.ny - 1));
  }
}

GoldenTrace golden_trace(const MethodResult& r, const std::vector<std::string>& comments) {
  const Trace& tr = r.trace;
  const Trace::FirmwareIo& io = tr.io;
  const auto rows = io.status.size();
  if (rows == 0 || rows != static_cast<std::size_t>(r.samples) || io.valid.size() != rows ||
      io.y.size() != rows * static_cast<std::size_t>(tr.ny) ||
      io.command.size() != rows * static_cast<std::size_t>(tr.nu))
    throw std::logic_error("golden_trace: the run has no complete firmware record (Scenario::record_firmware_io)");
  const std::string lane(mission::to_string(r.arithmetic));
  GoldenTrace g;
  g.trace = "srpctl-trace 1\n";
  for (const std::string& c : comments) g.trace += "# " + c + "\n";
  fw::Digest digest;
  const auto ny = static_cast<std::size_t>(tr.ny), nu = static_cast<std::size_t>(tr.nu);
  g.trace.reserve(g.trace.size() + rows * (4 + 17 * ny));
  g.expected.reserve(rows * (20 + lane.size() + 17 * nu));
  for (std::size_t k = 0; k < rows; ++k) {
    g.trace += io.valid[k] ? "m 1" : "m 0";
    for (std::size_t i = 0; i < ny; ++i) {
      g.trace += ' ';
      append_hex(g.trace, fw::ieee_bits(io.y[k * ny + i]), 16);
    }
    g.trace += '\n';
    g.expected += "u " + std::to_string(k) + " " + lane + " ";
    append_hex(g.expected, io.status[k], 8);
    for (std::size_t j = 0; j < nu; ++j) {
      const double c = io.command[k * nu + j];
      g.expected += ' ';
      append_hex(g.expected, fw::ieee_bits(c), 16);
      digest.add(c);
    }
    g.expected += '\n';
    digest.add(io.status[k]);
  }
  const fw::StepCounters& c = io.counters;
  g.expected += "n " + lane;
  fw::for_each_counter(c, [&](std::uint32_t v) {
    g.expected += " " + std::to_string(v);
    digest.add(v);
  });
  g.expected += "\nreplay digest ";
  append_hex(g.expected, digest.value(), 16);
  g.expected += " values " + std::to_string(digest.count()) + "\n";
  return g;
}

namespace detail {

void apply_sensor_faults(const Scenario& s, long k, MeasurementVector& y, bool& valid) {
  for (const SensorFault& f : s.sensor_faults) {
    if (k < f.first || k > f.last) continue;
    if (f.kind == SensorFault::Kind::drop) {
      valid = false;
      continue;
    }
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (f.axis >= 0 && i != f.axis) continue;
      switch (f.kind) {
        case SensorFault::Kind::nan:
          y(i) = std::numeric_limits<double>::quiet_NaN();
          break;
        case SensorFault::Kind::inf:
          y(i) = std::numeric_limits<double>::infinity();
          break;
        case SensorFault::Kind::minus_inf:
          y(i) = -std::numeric_limits<double>::infinity();
          break;
        case SensorFault::Kind::offset:
          y(i) += f.value_m;
          break;
        case SensorFault::Kind::set:
          y(i) = f.value_m;
          break;
        case SensorFault::Kind::drop:
          break;
      }
    }
  }
}

MeasurementVector raw_measurement(const Scenario& s, const astro::CartesianState& rho, const HillFrame& frame,
                                  const MeasurementVector& y, bool full_state) {
  const Eigen::Index d = s.dimension;
  Eigen::Vector3d dr = Eigen::Vector3d::Zero();
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  dr.head(d) = y.head(d);
  if (full_state) dv.head(d) = y.segment(d, d);
  if (s.hill) {
    const Vector6d inertial = inertial_deviation(frame, dr, dv);
    dr = inertial.head<3>();
    dv = inertial.tail<3>();
  }
  MeasurementVector out(y.size());
  out.head(d) = rho.r_N.head(d) + dr.head(d);
  if (full_state) out.segment(d, d) = rho.v_N.head(d) + dv.head(d);
  return out;
}

void record_firmware_io(Trace& tr, const MeasurementVector& y, bool valid, const StepOutput& so) {
  Trace::FirmwareIo& io = tr.io;
  io.y.insert(io.y.end(), y.data(), y.data() + y.size());
  io.valid.push_back(valid ? 1 : 0);
  io.command.insert(io.command.end(), so.command.data(), so.command.data() + so.command.size());
  io.status.push_back(so.status_word);
  io.counters = so.counters;
}

}  // namespace detail
}  // namespace srpctl::hostsim
