/* STM32F405 as QEMU 7.2's netduinoplus2 models it (hw/arm/stm32f405_soc.c; `info mtree` of the machine):
 * 1 MiB of flash at 0x08000000 (aliased at 0, where the core fetches its vector table at reset), 192 KiB of
 * SRAM at 0x20000000. The silicon (RM0090 section 2.3) has 112 KiB SRAM1 + 16 KiB SRAM2 there (128 KiB) and
 * 64 KiB of core-coupled memory at 0x10000000 that QEMU does not model: RAM is given as the 128 KiB both
 * have, so an image that links runs on both. Overflow is a link error. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

INCLUDE sections.ld
