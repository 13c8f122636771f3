// LEON3 (SPARC V8) start-up, the assembly half, shared by test and flight images: the trap table, the
// register-window overflow and underflow handlers, the reset entry and the entry of every other trap. As a
// top-level asm block in C++ so that the board needs no assembler language in CMake. The C++ half is
// startup.cpp; how a run ends is the runtime's (runtime.hpp: test_runtime.cpp or flight_runtime.cpp).
//
// Register windows (The SPARC Architecture Manual, Version 8, SPARC International 1992, sections 4.2 and
// 7.5, whose appendix D-style spill and fill handlers these are): compiled V8 code calls through save/restore;
// the LEON3 has 8 windows (NWINDOWS; the reset checks the WIM's width), one of which the WIM marks invalid. A
// save into it traps (window_overflow, trap type 0x05): the handler spills the oldest window to its stack
// frame and moves the invalid mark one window on; a restore into it (window_underflow, 0x06) fills the window
// from its frame. Every other trap is a processor fault (srpctl_leon3_fault). Interrupts are never enabled
// (PSR.PIL = 15; the boards poll their UART and timer).
#include "runtime.hpp"

// clang-format off
asm(R"(
  .equ NWINDOWS, 8
  .equ PSR_EF, 0x00001000          ! floating-point unit enabled
  .equ PSR_PIL, 0x00000F00         ! interrupt level 15: none taken
  .equ PSR_S, 0x00000080           ! supervisor
  .equ PSR_PS, 0x00000040
  .equ PSR_ET, 0x00000020          ! traps enabled
  .equ FRAME, 96                   ! the smallest V8 frame: 64 window save, 4 struct return, 24 arguments

  ! A trap-table entry of 4 instructions; the trap has put the trapped PC and nPC into %l1 and %l2.
  .macro TRAP handler
  sethi %hi(\handler), %l4
  jmp %l4 + %lo(\handler)
  rd %psr, %l0
  nop
  .endm

  .section .text.traps, "ax"
  .align 4096
  .global srpctl_leon3_trap_table
srpctl_leon3_trap_table:
  TRAP srpctl_leon3_reset          ! 0x00 reset
  TRAP srpctl_leon3_fault_entry    ! 0x01 instruction access exception
  TRAP srpctl_leon3_fault_entry    ! 0x02 illegal instruction
  TRAP srpctl_leon3_fault_entry    ! 0x03 privileged instruction
  TRAP srpctl_leon3_fault_entry    ! 0x04 fp disabled
  TRAP window_overflow             ! 0x05
  TRAP window_underflow            ! 0x06
  TRAP srpctl_leon3_fault_entry    ! 0x07 memory address not aligned
  TRAP srpctl_leon3_fault_entry    ! 0x08 fp exception
  .rept 256 - 9                    ! 0x09..0xFF: data access, tag overflow, interrupts, trap instructions
  TRAP srpctl_leon3_fault_entry
  .endr

  .text
  .align 4
  .global srpctl_leon3_reset
  .type srpctl_leon3_reset, #function
srpctl_leon3_reset:
  ! Supervisor, traps disabled, FPU enabled, no interrupts, window 0.
  set PSR_EF | PSR_PIL | PSR_S | PSR_PS, %g1
  wr %g1, %psr
  nop; nop; nop
  set srpctl_leon3_trap_table, %g1
  wr %g1, %tbr
  ! NWINDOWS: the WIM implements one bit per window; another count than 8 is a fault.
  set 0xFFFFFFFF, %g1
  wr %g1, %wim
  nop; nop; nop
  rd %wim, %g1
  cmp %g1, (1 << NWINDOWS) - 1
  bne srpctl_leon3_fault_entry
  nop
  ! The window above window 0 (the first frame's caller) is the invalid one.
  wr %g0, 1 << 1, %wim
  nop; nop; nop
  set __stack_top__, %sp
  sub %sp, FRAME, %sp
  mov %g0, %fp
  ! Round to nearest, no FP trap enabled: the IEEE default results, as on the other targets.
  set srpctl_leon3_zero, %g1
  ld [%g1], %fsr
  ! Traps on: from here window overflow and underflow are handled.
  set PSR_EF | PSR_PIL | PSR_S | PSR_PS | PSR_ET, %g1
  wr %g1, %psr
  nop; nop; nop
  call srpctl_leon3_start          ! startup.cpp: .data, .bss, constructors, main; never returns
  nop
  ba srpctl_leon3_fault_entry
  nop
  .size srpctl_leon3_reset, . - srpctl_leon3_reset

  ! Spill window CWP-1 (the oldest) to its frame; the trap window is the invalid one.
window_overflow:
  mov %wim, %l3
  mov %g1, %l7
  srl %l3, 1, %g1                  ! the WIM rotated right by one: the next invalid window
  sll %l3, NWINDOWS - 1, %l4
  or %l4, %g1, %g1
  save                             ! into the window to spill
  mov %g1, %wim
  nop; nop; nop
  std %l0, [%sp + 0]
  std %l2, [%sp + 8]
  std %l4, [%sp + 16]
  std %l6, [%sp + 24]
  std %i0, [%sp + 32]
  std %i2, [%sp + 40]
  std %i4, [%sp + 48]
  std %i6, [%sp + 56]
  restore                          ! back to the trap window
  mov %l7, %g1
  jmp %l1                          ! execute the save again
  rett %l2

  ! Fill window CWP+2 (the restore's target, two above the trap window) from its frame.
window_underflow:
  mov %wim, %l3
  sll %l3, 1, %l4                  ! the WIM rotated left by one
  srl %l3, NWINDOWS - 1, %l5
  or %l5, %l4, %l5
  mov %l5, %wim
  nop; nop; nop
  restore
  restore                          ! into the window to fill
  ldd [%sp + 0], %l0
  ldd [%sp + 8], %l2
  ldd [%sp + 16], %l4
  ldd [%sp + 24], %l6
  ldd [%sp + 32], %i0
  ldd [%sp + 40], %i2
  ldd [%sp + 48], %i4
  ldd [%sp + 56], %i6
  save
  save                             ! back to the trap window
  jmp %l1                          ! execute the restore again
  rett %l2

  ! Any other trap. Traps stay disabled: a trap now is error mode, which QEMU reports by aborting, a run
  ! without a status that leon3_run.py fails. No window is invalid any more, so the C++ below cannot trap on
  ! save or restore; it runs on a stack of its own (leon3.ld) with the trap base register, whose bits 4..11
  ! are the trap type, as its argument.
  .global srpctl_leon3_fault_entry
srpctl_leon3_fault_entry:
  wr %g0, 0, %wim
  nop; nop; nop
  set __fault_stack_top__, %sp
  sub %sp, FRAME, %sp
  mov %g0, %fp
  rd %tbr, %o0
  call srpctl_leon3_fault
  nop
1:
  ba 1b
  nop

  .section .rodata
  .align 4
srpctl_leon3_zero:
  .word 0
  .text
)");
// clang-format on
