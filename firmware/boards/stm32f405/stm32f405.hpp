// STM32F405 registers used by the board (RM0090 rev 19, "STM32F405/415, STM32F407/417, STM32F427/437 and
// STM32F429/439 advanced Arm-based 32-bit MCUs", the sections named at each block), and the board's clocks.
#pragma once

#include <cstdint>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform::stm32f405 {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// RCC (section 7.3): CR, PLLCFGR, CFGR, AHB1ENR, APB1ENR, APB2ENR.
constexpr std::uintptr_t kRccCr = 0x40023800u, kRccPllcfgr = 0x40023804u, kRccCfgr = 0x40023808u;
constexpr std::uintptr_t kRccAhb1enr = 0x40023830u, kRccApb1enr = 0x40023840u, kRccApb2enr = 0x40023844u;
// FLASH_ACR (section 3.9.1), PWR_CR (section 5.4.1), GPIOA (section 8.4).
constexpr std::uintptr_t kFlashAcr = 0x40023C00u, kPwrCr = 0x40007000u;
constexpr std::uintptr_t kGpioaModer = 0x40020000u, kGpioaAfrh = 0x40020024u;
// USART1 (section 30.6): SR, DR, BRR, CR1.
constexpr std::uintptr_t kUsart1 = 0x40011000u;

/// The APB2 clock USART1 runs on [Hz], as board_init() set it.
std::uint32_t pclk2_hz() noexcept;

}  // namespace srpctl::platform::stm32f405
