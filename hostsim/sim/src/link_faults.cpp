// The HIL link's fault injector (link_faults.hpp).
#include "srpctl/hostsim/link_faults.hpp"

#include <charconv>

#include "srpctl/link/frame.hpp"

namespace srpctl::hostsim {

const char* to_string(LinkFault f) {
  switch (f) {
    case LinkFault::corrupt:
      return "corrupt";
    case LinkFault::truncate:
      return "truncate";
    case LinkFault::oversize:
      return "oversize";
    case LinkFault::duplicate:
      return "duplicate";
    case LinkFault::reorder:
      return "reorder";
    case LinkFault::drop:
      return "drop";
    case LinkFault::garbage:
      return "garbage";
  }
  return "?";
}

bool LinkFaultSpec::empty() const {
  for (const auto& d : probability)
    for (const double p : d)
      if (p > 0.0) return false;
  return schedule.empty() && silences.empty();
}

namespace {

[[noreturn]] void bad(const std::string& item, const std::string& what) {
  throw std::invalid_argument("--link-faults: \"" + item + "\": " + what);
}

SampleSpan parse_samples(const std::string& item, const std::string& text) {
  try {
    return parse_sample_span(text);
  } catch (const std::invalid_argument& e) {
    bad(item, e.what());
  }
}

}  // namespace

LinkFaultSpec parse_link_faults(const std::string& text) {
  LinkFaultSpec spec;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) {
      if (comma == text.size()) break;
      bad(item, "empty item");
    }
    if (item.rfind("seed=", 0) == 0) {
      const std::string v = item.substr(5);
      const auto r = std::from_chars(v.data(), v.data() + v.size(), spec.seed);
      if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
        bad(item, "expected seed=N, N from 0 to 2^64-1");
      continue;
    }
    if (item.rfind("silence@", 0) == 0) {
      spec.silences.push_back(parse_samples(item, item.substr(8)));
      continue;
    }
    std::string rest = item;
    int direction = -1;  // both
    if (rest.rfind("tx.", 0) == 0) {
      direction = 0;
      rest = rest.substr(3);
    } else if (rest.rfind("rx.", 0) == 0) {
      direction = 1;
      rest = rest.substr(3);
    }
    const auto op = rest.find_first_of("=@");
    if (op == std::string::npos) bad(item, "expected [tx.|rx.]KIND=P, [tx.|rx.]KIND@SPAN, silence@SPAN or seed=N");
    const std::string name = rest.substr(0, op);
    const LinkFault* kind = nullptr;
    for (const LinkFault& f : kAllLinkFaults)
      if (name == to_string(f)) kind = &f;
    if (kind == nullptr)
      bad(item,
          "unknown fault \"" + name + "\"; expected corrupt, truncate, oversize, duplicate, reorder, drop or garbage");
    const auto index = static_cast<std::size_t>(*kind);
    if (rest[op] == '=') {
      const std::string v = rest.substr(op + 1);
      double p = -1.0;
      const auto r = std::from_chars(v.data(), v.data() + v.size(), p);
      if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || !(p >= 0.0 && p <= 1.0))
        bad(item, "expected a probability from 0 to 1 after '='");
      for (int d = 0; d < 2; ++d)
        if (direction < 0 || direction == d) spec.probability[static_cast<std::size_t>(d)][index] = p;
    } else {
      spec.schedule.push_back(
          {direction == 1 ? LinkDirection::rx : LinkDirection::tx, *kind, parse_samples(item, rest.substr(op + 1))});
    }
  }
  return spec;
}

LinkFaultInjector::LinkFaultInjector(LinkFaultSpec spec) : spec_(std::move(spec)), rng_(spec_.seed) {}

void LinkFaultInjector::set_sample(long k) {
  if (k != k_) first_of_sample_ = {true, true};
  k_ = k;
}

std::string LinkFaultInjector::apply(LinkDirection d, const std::string& frame) {
  const auto di = static_cast<std::size_t>(d);
  const bool first = first_of_sample_[di];
  first_of_sample_[di] = false;
  for (const SampleSpan& s : spec_.silences) {
    if (s.contains(k_)) {
      ++silenced_;
      return {};
    }
  }
  std::array<bool, kLinkFaultKinds> hit{};
  for (std::size_t i = 0; i < kLinkFaultKinds; ++i) {
    const double p = spec_.probability[di][i];
    if (p > 0.0 && rng_.uniform() < p) hit[i] = true;  // one draw per enabled kind and frame: reproducible
  }
  if (first) {
    for (const auto& s : spec_.schedule)
      if (s.direction == d && s.samples.contains(k_)) hit[static_cast<std::size_t>(s.kind)] = true;
  }
  std::string out = frame;
  const auto index = [this](std::size_t n) { return static_cast<std::size_t>(rng_.next_u64() % n); };
  const auto count = [this, di](LinkFault f) { ++injected_[di][static_cast<std::size_t>(f)]; };
  // Order: what happens to the frame's bytes first, then what happens to the frame as a whole.
  if (hit[static_cast<std::size_t>(LinkFault::corrupt)] && out.size() > 2) {
    const std::size_t at = 1 + index(out.size() - 2);  // not the delimiters
    out[at] = static_cast<char>(static_cast<unsigned char>(out[at]) ^ (1u << index(8)));
    count(LinkFault::corrupt);
  }
  if (hit[static_cast<std::size_t>(LinkFault::truncate)] && out.size() > 3) {
    const std::size_t keep = 1 + index(out.size() - 3);  // 1 .. size-3 encoded bytes of size-2
    out = out.substr(0, 1 + keep) + std::string(1, '\0');
    count(LinkFault::truncate);
  }
  if (hit[static_cast<std::size_t>(LinkFault::oversize)]) {
    out = std::string(1, '\0');
    for (std::size_t i = 0; i < link::kMaxEncoded + 16; ++i) out += static_cast<char>(1 + index(255));
    out += '\0';
    count(LinkFault::oversize);
  }
  if (hit[static_cast<std::size_t>(LinkFault::garbage)]) {
    std::string junk;
    const std::size_t n = 8 + index(40);
    for (std::size_t i = 0; i < n; ++i) junk += static_cast<char>(index(256));
    out = junk + out;
    count(LinkFault::garbage);
  }
  if (hit[static_cast<std::size_t>(LinkFault::duplicate)]) {
    out += out;
    count(LinkFault::duplicate);
  }
  if (hit[static_cast<std::size_t>(LinkFault::drop)]) {
    out.clear();
    count(LinkFault::drop);
  }
  // A reordered frame is held back and crosses right after the first frame of a later sample in its
  // direction: it arrives after a newer one (stop and wait: meanwhile the request was retried).
  if (hit[static_cast<std::size_t>(LinkFault::reorder)] && !out.empty() && held_[di].empty()) {
    held_[di] = out;
    held_k_[di] = k_;
    count(LinkFault::reorder);
    return {};
  }
  if (!held_[di].empty() && k_ != held_k_[di]) {
    out += held_[di];
    held_[di].clear();
  }
  return out;
}

}  // namespace srpctl::hostsim
