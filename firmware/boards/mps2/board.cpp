// MPS2 (AN386 Cortex-M4F, AN500 Cortex-M7): the FPGA images run the core and the peripherals at a fixed
// 25 MHz (QEMU's hw/arm/mps2.c: SYSCLK_FRQ); there is nothing to set up.
#include "srpctl/platform/board.hpp"

#include "arm_m_board.hpp"

namespace srpctl::platform {
namespace {
constexpr std::uint32_t kSysclkHz = 25000000u;
}  // namespace

Clock board_init() noexcept {
  arm_m::clock_start();
  return Clock{kSysclkHz, ClockSource::kFixed};
}

std::uint32_t arm_m::core_hz() noexcept { return kSysclkHz; }

}  // namespace srpctl::platform
