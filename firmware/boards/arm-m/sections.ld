/* The sections of every Arm M-profile image (included by each board's linker script after its MEMORY, which
 * names the regions FLASH and RAM): vector table first, code and constants in FLASH, .data copied to RAM by
 * the reset handler (vectors.cpp), .bss zeroed, the stack at the top of RAM. */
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
  ASSERT(__stack_size__ >= 16K, "sections.ld: less than 16 KiB left for the stack")
}
