// A test image of the stm32f405 board: the USART receive path's verdicts on every SR error bit. QEMU never sets
// FE, NF or ORE (its USART has no line to err), so the status words here are the ones RM0090 section 30.6.1
// describes for each error, fed to the verdict the driver takes on every byte (link_transport.cpp). Exit 0
// when every error is counted once in its own counter and only the good bytes are kept.
#include "usart_rx.hpp"

#include <cstdint>

#include "srpctl/platform/board.hpp"
#include "srpctl/platform/console.hpp"

namespace {

namespace sp = srpctl::platform;
namespace st = srpctl::platform::stm32f405;

int g_failures = 0;

void expect(bool ok, const char* what) {
  if (!ok) {
    sp::console_print("usart_rx_test: FAILED: ");
    sp::console_print(what);
    sp::console_print("\n");
    ++g_failures;
  }
}

}  // namespace

int main() {
  sp::BoardCounters c;
  expect(st::received_byte_is_data(st::kSrRxne | st::kSrTxe, c), "a clean byte is data");
  expect(c.uart_overruns == 0 && c.uart_framing == 0 && c.uart_noise == 0, "a clean byte counts nothing");
  expect(st::received_byte_is_data(st::kSrRxne | st::kSrOre, c), "the byte after an overrun is data");
  expect(c.uart_overruns == 1, "an overrun is counted");
  expect(!st::received_byte_is_data(st::kSrRxne | st::kSrFe, c), "a framing error drops the byte");
  expect(c.uart_framing == 1, "a framing error is counted");
  expect(!st::received_byte_is_data(st::kSrRxne | st::kSrNf, c), "noise drops the byte");
  expect(c.uart_noise == 1, "noise is counted");
  // All three at once (a burst of line noise): each counted, the byte dropped.
  expect(!st::received_byte_is_data(st::kSrRxne | st::kSrOre | st::kSrFe | st::kSrNf, c), "every error drops it");
  expect(c.uart_overruns == 2 && c.uart_framing == 2 && c.uart_noise == 1, "FE before NF: one verdict per byte");
  // A counter at the top of its range wraps (uint32, modulo 2^32), no undefined behaviour.
  c.uart_noise = 0xFFFFFFFFu;
  expect(!st::received_byte_is_data(st::kSrRxne | st::kSrNf, c) && c.uart_noise == 0u, "counters wrap");
  sp::console_print(g_failures == 0 ? "usart_rx_test: every USART error counted and survived\n" : "");
  return g_failures == 0 ? 0 : 1;
}
