// A test image of the leon3 board: the APBUART receive path's accounting of every STATUS error bit. QEMU never
// sets OV, PE, FE or BR (its UART has no line to err), so the status words here are the ones the GRLIB manual
// describes for each error, fed to the verdict the driver takes on every STATUS read (apbuart.hpp). Exit 0 when
// every error is counted once in its own counter, a clean word counts nothing, and the counters wrap.
#include <cstdint>

#include "apbuart.hpp"
#include "srpctl/platform/board.hpp"
#include "srpctl/platform/console.hpp"

namespace {

namespace sp = srpctl::platform;
namespace l3 = srpctl::platform::leon3;

int g_failures = 0;

void expect(bool ok, const char* what) {
  if (!ok) {
    sp::console_print("apbuart_rx_test: FAILED: ");
    sp::console_print(what);
    sp::console_print("\n");
    ++g_failures;
  }
}

}  // namespace

int main() {
  constexpr std::uint32_t kIdle = 0x6u;  // TS | TE, what QEMU's STATUS reads
  sp::BoardCounters c;
  expect(!l3::count_receive_errors(kIdle | l3::kDataReady, c), "a clean byte is no error");
  expect(c.uart_overruns == 0 && c.uart_framing == 0 && c.uart_noise == 0, "a clean byte counts nothing");
  expect(l3::count_receive_errors(kIdle | l3::kDataReady | l3::kOverrun, c) && c.uart_overruns == 1,
         "an overrun is counted");
  expect(l3::count_receive_errors(kIdle | l3::kFramingError, c) && c.uart_framing == 1, "a framing error is counted");
  expect(l3::count_receive_errors(kIdle | l3::kBreak, c) && c.uart_framing == 2, "a break counts as framing");
  expect(l3::count_receive_errors(kIdle | l3::kParityError, c) && c.uart_noise == 1, "a parity error is noise");
  expect(l3::count_receive_errors(kIdle | l3::kErrors, c) && c.uart_overruns == 2 && c.uart_framing == 3 &&
             c.uart_noise == 2,
         "every error at once: each counter once");
  c.uart_noise = 0xFFFFFFFFu;
  expect(l3::count_receive_errors(l3::kParityError, c) && c.uart_noise == 0u, "counters wrap");
  // The driver itself on QEMU's UART: no error bits, so its reads count nothing.
  (void)l3::uart_status();
  expect(sp::board_counters().uart_overruns == 0 && sp::board_counters().uart_framing == 0 &&
             sp::board_counters().uart_noise == 0,
         "QEMU's STATUS shows no error");
  sp::console_print(g_failures == 0 ? "apbuart_rx_test: every APBUART error counted and survived\n" : "");
  return g_failures == 0 ? 0 : 1;
}
