/* Memory map of the Arm MPS2 FPGA images as QEMU models them (mps2-an386: Cortex-M4F,
 * mps2-an500: Cortex-M7): SSRAM1 at 0x00000000 holds code and constants, SSRAM2/3 at 0x20000000 data
 * and stack. 256 KiB of RAM is far more than any control step needs; overflow is a link error. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 256K
}

ENTRY(srpctl_reset_handler)

/* The reset handler calls main through this alias (ISO C++ forbids calling main by name). */
srpctl_program_main = main;

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
  __stack_size__ = __stack_top__ - __bss_end__;
  ASSERT(__stack_size__ >= 16K, "mps2.ld: less than 16 KiB left for the stack")
}
