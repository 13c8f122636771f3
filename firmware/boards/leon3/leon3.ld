/* Memory map of QEMU's leon3_generic (hw/sparc/leon3.c): RAM at 0x40000000 (the SDRAM of GRLIB's reference
 * designs, as on the GR712RC's boards), loaded whole by QEMU's -kernel. .data runs where it is and keeps its
 * initial values at a load address after .rodata, copied at start-up (startup.cpp), so that a restart begins
 * from them. 1 MiB in all is far more than any control step needs (QEMU gives the machine more); overflow is a link
 * error. The APB peripherals are at 0x80000000 (apbuart.hpp, board.cpp). */
MEMORY
{
  IMAGE (rx) : ORIGIN = 0x40000000, LENGTH = 512K  /* code, constants, .data's initial values */
  RAM (rwx)  : ORIGIN = 0x40080000, LENGTH = 512K  /* .data, .bss, the stacks */
  HOST_INPUT (r) : ORIGIN = 0x40100000, LENGTH = 16M  /* a test image's input, put there by the runner */
}

/* Where leon3_run.py has QEMU load a test image's input (-device loader; test_runtime.cpp reads it): the runner
 * takes the address from this symbol of the image. */
srpctl_leon3_input = ORIGIN(HOST_INPUT);
srpctl_leon3_input_end = ORIGIN(HOST_INPUT) + LENGTH(HOST_INPUT);

ENTRY(srpctl_leon3_reset)

/* The start-up calls main through this alias (ISO C++ forbids calling main by name). */
srpctl_program_main = main;

SECTIONS
{
  .text :
  {
    KEEP(*(.text.traps))      /* the trap table, 4 KiB aligned for %tbr */
    *(.text .text.*)
  } > IMAGE

  .rodata : { *(.rodata .rodata.*) . = ALIGN(8); } > IMAGE

  .init_array :
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > IMAGE

  .data :
  {
    . = ALIGN(8);
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end__ = .;
  } > RAM AT > IMAGE
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(8);
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM

  /* The fault handler's own stack (start.S), then the program's, growing down from the end of RAM. */
  .fault_stack (NOLOAD) : { . = ALIGN(8); . += 4K; __fault_stack_top__ = .; } > RAM

  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
  __stack_size__ = __stack_top__ - __fault_stack_top__;
  ASSERT(__stack_size__ >= 64K, "leon3.ld: less than 64 KiB left for the stack")

  /DISCARD/ : { *(.eh_frame*) *(.comment) }
}
