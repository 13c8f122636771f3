// The seeded fault injector of hostsim's end of the HIL link (`hostsim hil --link-faults SPEC`,
// docs/hostsim.md "Link faults"). It sits between the link and the pipes, in both directions: frames
// the host sends (tx, host -> peer) and frames it receives (rx, peer -> host) are each passed through
// apply() whole, so the peer is the unmodified firmware image.
//
// SPEC: comma-separated items
//   seed=N               the injector's random stream (default 1; hostsim's xoshiro256**, random.hpp)
//   [tx.|rx.]KIND=P      each frame of that direction (both without a prefix) gets KIND with probability P
//   [tx.|rx.]KIND@SPAN   the first frame of each sample of SPAN in that direction (tx without a prefix) gets KIND
//   silence@SPAN         the peer is silent for the samples of SPAN: every frame both ways is lost
// SPAN: K, K-LAST or K+COUNT (sample_span.hpp, the grammar --sensor-faults uses too).
// KIND: corrupt (one bit of one byte flipped), truncate (cut short), oversize (replaced by more than a
// frame's largest encoding), duplicate (sent twice), reorder (held back, delivered right after the first frame of
// a later sample in its direction: after a newer frame), drop (lost), garbage (random bytes, zeros included, put before
// it).
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/hostsim/random.hpp"
#include "srpctl/hostsim/sample_span.hpp"

namespace srpctl::hostsim {

enum class LinkFault { corrupt, truncate, oversize, duplicate, reorder, drop, garbage };
inline constexpr LinkFault kAllLinkFaults[] = {LinkFault::corrupt,   LinkFault::truncate, LinkFault::oversize,
                                               LinkFault::duplicate, LinkFault::reorder,  LinkFault::drop,
                                               LinkFault::garbage};
inline constexpr std::size_t kLinkFaultKinds = 7;
const char* to_string(LinkFault f);

enum class LinkDirection { tx = 0, rx = 1 };

struct LinkFaultSpec {
  std::uint64_t seed = 1;
  std::array<std::array<double, kLinkFaultKinds>, 2> probability{};  // [direction][kind]
  struct Scheduled {
    LinkDirection direction;
    LinkFault kind;
    SampleSpan samples;
  };
  std::vector<Scheduled> schedule;
  std::vector<SampleSpan> silences;
  bool empty() const;
};

/// Parses SPEC; throws std::invalid_argument naming the item and what is expected.
LinkFaultSpec parse_link_faults(const std::string& spec);

class LinkFaultInjector {
 public:
  explicit LinkFaultInjector(LinkFaultSpec spec);

  /// The sample the link is serving now (-1: the handshake); a scheduled fault hits the first frame of
  /// its direction after this call for sample K.
  void set_sample(long k);

  /// One whole frame (0x00, COBS, 0x00) about to cross in `d`; returns the bytes that cross instead.
  std::string apply(LinkDirection d, const std::string& frame);

  /// Faults injected, per direction and kind; frames lost to silence.
  const std::array<std::array<std::uint32_t, kLinkFaultKinds>, 2>& injected() const { return injected_; }
  std::uint32_t silenced() const { return silenced_; }

 private:
  LinkFaultSpec spec_;
  Random rng_;
  long k_ = -1;
  std::array<bool, 2> first_of_sample_{};
  std::array<std::string, 2> held_;  // reorder: the frame held back per direction
  std::array<long, 2> held_k_{};     // and the sample it belongs to
  std::array<std::array<std::uint32_t, kLinkFaultKinds>, 2> injected_{};
  std::uint32_t silenced_ = 0;
};

}  // namespace srpctl::hostsim
