// Replay: the loop of one mission driven by a recorded measurement sequence (docs/trace-format.md),
// every emitted arithmetic side by side, or one of them (`replay_<mission> TRACE ARITH`: a closed-loop golden
// trace of that arithmetic), the commands, statuses and counters written bit-exact as text.
// The same source runs on bare metal (trace read through semihosting, -append "TRACE [ARITH]") and Linux
// (file or stdin). Compiled once per mission (srpctl_add_mission): "srpctl/mission.hpp" names the
// mission's generated header as srpctl::mission, whose Lanes are the arithmetics. Exit status: 0 replayed, 2 malformed
// trace (line reported) or an arithmetic the image does not have, 1 no input.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

#include "mission_step.hpp"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/digest.hpp"
#include "srpctl/firmware/lanes.hpp"
#include "srpctl/mission.hpp"
#include "srpctl/platform/board.hpp"
#include "srpctl/platform/console.hpp"

namespace {

namespace gains = srpctl::mission;
using Lanes = gains::Lanes;
using srpctl::fw::Arithmetic;
using srpctl::fw::Vec;
using srpctl::mission_step::step_measured;
namespace platform = srpctl::platform;

constexpr std::size_t NU = gains::kInputs;
constexpr std::size_t NY = gains::kOutputs;

// Buffered line reader over platform::input_read. Lines longer than the buffer are malformed: next() then
// returns nullptr with overlong() set.
class LineReader {
 public:
  // The next line without its newline, or nullptr at the end of the input or at an overlong line.
  const char* next() {
    for (;;) {
      for (std::size_t i = start_; i < end_; ++i) {
        if (buffer_[i] == '\n') {
          buffer_[i] = '\0';
          const char* line = buffer_ + start_;
          start_ = i + 1;
          return line;
        }
      }
      if (start_ > 0) {  // keep the partial line at the front
        std::memmove(buffer_, buffer_ + start_, end_ - start_);
        end_ -= start_;
        start_ = 0;
      }
      if (end_ == sizeof buffer_ - 1) {  // no newline in 511 bytes
        overlong_ = true;
        return nullptr;
      }
      const long n = platform::input_read(buffer_ + end_, sizeof buffer_ - 1 - end_);
      if (n <= 0) {
        if (end_ == 0) return nullptr;
        buffer_[end_] = '\0';  // a last line without newline
        end_ = 0;
        return buffer_;
      }
      end_ += static_cast<std::size_t>(n);
    }
  }

  // A line of more than 510 characters and its newline (docs/trace-format.md: lines are at most 511 bytes).
  bool overlong() const { return overlong_; }

 private:
  char buffer_[512];
  std::size_t start_ = 0;
  std::size_t end_ = 0;
  bool overlong_ = false;
};

// Parses exactly 16 hex digits (a double's bits) followed by a space or the end.
bool parse_hex64(const char*& p, std::uint64_t& v) {
  v = 0;
  for (int i = 0; i < 16; ++i) {
    const char c = *p++;
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (c >= 'a' && c <= 'f')
      d = c - 'a' + 10;
    else
      return false;
    v = (v << 4) | static_cast<std::uint64_t>(d);
  }
  return *p == ' ' || *p == '\0';
}

void print_hex(std::uint64_t v, int digits) {
  char out[17];
  for (int i = digits - 1; i >= 0; --i) {
    out[i] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  platform::console_write(out, static_cast<std::size_t>(digits));
}

// One step of a lane: its command bits and status printed and digested.
template <typename Controller>
void step_lane(Arithmetic a, Controller& controller, srpctl::mission_step::Guidance& guidance, std::uint32_t k,
               const Vec<double, NY>& y, bool valid, srpctl::fw::Digest& digest) {
  Vec<double, NU> u{};
  const srpctl::fw::StepStatus status = step_measured(controller, guidance, k, y, valid, u);
  platform::console_print("u ");
  platform::console_print_u64(k);
  platform::console_print(" ");
  platform::console_print(srpctl::fw::name(a));
  platform::console_print(" ");
  print_hex(srpctl::fw::status_word(status), 8);
  for (const double c : u) {
    platform::console_print(" ");
    print_hex(srpctl::fw::ieee_bits(c), 16);
    digest.add(c);
  }
  platform::console_print("\n");
  digest.add(srpctl::fw::status_word(status));
}

template <typename Controller>
void print_counters(Arithmetic a, const Controller& controller, srpctl::fw::Digest& digest) {
  const srpctl::fw::StepCounters& c = controller.counters();

  platform::console_print("n ");
  platform::console_print(srpctl::fw::name(a));
  srpctl::fw::for_each_counter(c, [&digest](std::uint32_t v) {
    platform::console_print(" ");
    platform::console_print_u64(v);
    digest.add(v);
  });
  platform::console_print("\n");
}

int fail(std::uint32_t line, const char* what) {
  platform::console_print("replay: trace line ");
  platform::console_print_u64(line);
  platform::console_print(": error: ");
  platform::console_print(what);
  platform::console_print("\n");
  return 2;
}

int replay(int argc, char** argv) {
  (void)
      platform::board_init();  // the board's clocks, as the flight image has them (the digest does not depend on them)
  if (!platform::input_open(argc, argv)) {
    platform::console_print("replay: error: cannot open the trace\n");
    return 1;
  }
  const char* only = platform::input_argument();
  // `only`: the one lane to replay (nullptr: every lane).
  bool selected[srpctl::fw::kArithmeticCount] = {};
  bool known = only == nullptr;
  for (const Arithmetic a : Lanes::kArithmetics) {
    selected[static_cast<unsigned>(a)] = only == nullptr || std::strcmp(only, srpctl::fw::name(a)) == 0;
    known = known || selected[static_cast<unsigned>(a)];
  }
  if (!known) {
    platform::console_print("replay: error: arithmetic \"");
    platform::console_print(only);
    platform::console_print("\": expected one this image has:");
    for (const Arithmetic a : Lanes::kArithmetics) {
      platform::console_print(" ");
      platform::console_print(srpctl::fw::name(a));
    }
    platform::console_print("\n");
    return 2;
  }
  srpctl::fw::Digest digest;
  Lanes::Controllers controllers = Lanes::make();
  srpctl::mission_step::Guidance guidance;
  LineReader reader;
  std::uint32_t line_number = 0;
  std::uint32_t k = 0;
  bool header = false;
  while (const char* line = reader.next()) {
    ++line_number;
    if (line[0] == '#' || line[0] == '\0') continue;
    if (!header) {
      if (std::strcmp(line, "srpctl-trace 1") != 0) return fail(line_number, "the first line must be 'srpctl-trace 1'");
      header = true;
      continue;
    }
    if (line[0] != 'm' || line[1] != ' ' || (line[2] != '0' && line[2] != '1') || line[3] != ' ')
      return fail(line_number, "expected 'm VALID Y...' with VALID 0 or 1");
    const bool valid = line[2] == '1';
    const char* p = line + 4;
    Vec<double, NY> y{};
    for (std::size_t i = 0; i < NY; ++i) {
      std::uint64_t bits = 0;
      if (i > 0 && *p++ != ' ') return fail(line_number, "measurements are separated by one space");
      if (!parse_hex64(p, bits))
        return fail(line_number, "a measurement is 16 lower-case hex digits (IEEE binary64 bits)");
      y[i] = srpctl::fw::ieee_value<double>(bits);
    }
    if (*p != '\0') return fail(line_number, "more measurements than the mission's outputs");
    Lanes::for_each(controllers, [&](Arithmetic a, auto& controller) {
      if (selected[static_cast<unsigned>(a)]) step_lane(a, controller, guidance, k, y, valid, digest);
    });
    ++k;
  }
  // Found by tests/fuzz/replay_fuzz.cpp: an overlong line used to end the trace silently (exit 0, the rest
  // of the steps never replayed).
  if (reader.overlong()) return fail(line_number + 1, "a line is longer than 511 bytes");
  if (!header) return fail(line_number, "empty trace");
  Lanes::for_each(controllers, [&](Arithmetic a, auto& controller) {
    if (selected[static_cast<unsigned>(a)]) print_counters(a, controller, digest);
  });
  platform::console_print("replay digest ");
  platform::console_print_hex64(digest.value());
  platform::console_print(" values ");
  platform::console_print_u64(digest.count());
  platform::console_print("\n");
  return 0;
}

}  // namespace

#if SRPCTL_REPLAY_BAREMETAL
int main() { return replay(0, nullptr); }
#else
int main(int argc, char** argv) { return replay(argc, argv); }
#endif
