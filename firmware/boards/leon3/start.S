/* LEON3 (SPARC V8) start-up: the trap table, the register-window overflow and underflow handlers, the
 * reset entry and the end of a run. Everything else the start-up does is C++ (startup.cpp).
 *
 * Register windows (The SPARC Architecture Manual, Version 8, SPARC International 1992, sec. 4.2 and
 * appendix D; the handlers are the classic ones of that appendix): compiled V8 code calls through
 * save/restore; LEON3 has 8 windows (NWINDOWS, checked at reset), one of which the WIM marks invalid. A save
 * into it traps (window_overflow, tt 0x05): the handler spills the oldest window to its stack frame and
 * moves the invalid mark one window on; a restore into it (window_underflow, tt 0x06) fills the window from
 * its frame. Every other trap ends the run as a processor fault (status 135, startup.cpp). Interrupts are
 * never enabled (PSR.PIL = 15).
 *
 * A run ends (srpctl_leon3_shutdown) with traps disabled (PSR.ET = 0) by `ta 0`: a trap with ET = 0 puts a
 * V8 processor into error mode; QEMU's LEON3 (CPU_FEATURE_TA0_SHUTDOWN, target/sparc/int32_helper.c) shuts
 * the machine down on exactly that trap. The status has gone out on the console before (leon3_run.py). */

#define NWINDOWS 8
#define PSR_EF  0x00001000  /* floating-point unit enabled */
#define PSR_PIL 0x00000F00  /* interrupt level 15: none taken */
#define PSR_S   0x00000080  /* supervisor */
#define PSR_PS  0x00000040
#define PSR_ET  0x00000020  /* traps enabled */
#define FRAME   96          /* the smallest V8 frame: 64 window save, 4 struct return, 24 arguments, 8-aligned */

/* A trap-table entry of 4 instructions: %l1/%l2 hold the trapped PC/nPC (set by the trap). */
#define TRAP(handler) sethi %hi(handler), %l4; jmp %l4 + %lo(handler); rd %psr, %l0; nop
#define FAULT TRAP(srpctl_leon3_fault_entry)

  .section .text.traps, "ax"
  .align 4096
  .global srpctl_leon3_trap_table
srpctl_leon3_trap_table:
  TRAP(srpctl_leon3_reset)        /* 0x00 reset */
  FAULT                           /* 0x01 instruction access exception */
  FAULT                           /* 0x02 illegal instruction */
  FAULT                           /* 0x03 privileged instruction */
  FAULT                           /* 0x04 fp disabled */
  TRAP(window_overflow)           /* 0x05 */
  TRAP(window_underflow)          /* 0x06 */
  FAULT                           /* 0x07 memory address not aligned */
  FAULT                           /* 0x08 fp exception */
  .rept 256 - 9
  FAULT                           /* 0x09..0xFF: data access, tag overflow, interrupts, trap instructions */
  .endr

  .text
  .align 4
  .global srpctl_leon3_reset
  .type srpctl_leon3_reset, #function
srpctl_leon3_reset:
  /* Supervisor, traps disabled, FPU enabled, no interrupts, window 0. */
  set PSR_EF | PSR_PIL | PSR_S | PSR_PS, %g1
  wr %g1, %psr
  nop; nop; nop
  set srpctl_leon3_trap_table, %g1
  wr %g1, %tbr
  /* NWINDOWS: the WIM implements one bit per window. Another count than 8 is a fault. */
  set 0xFFFFFFFF, %g1
  wr %g1, %wim
  nop; nop; nop
  rd %wim, %g1
  cmp %g1, (1 << NWINDOWS) - 1
  bne srpctl_leon3_fault_entry
  nop
  /* The window above window 0 (the caller of the first frame) is the invalid one. */
  wr %g0, 1 << 1, %wim
  nop; nop; nop
  set __stack_top__, %sp
  sub %sp, FRAME, %sp
  mov %g0, %fp
  /* Round to nearest, no FP trap enabled (the IEEE default results, as on the other targets). */
  set srpctl_leon3_zero, %g1
  ld [%g1], %fsr
  /* Traps on: from here window overflow/underflow are handled. */
  set PSR_EF | PSR_PIL | PSR_S | PSR_PS | PSR_ET, %g1
  wr %g1, %psr
  nop; nop; nop
  call srpctl_leon3_start  /* startup.cpp: .bss, constructors, main, the end of the run; never returns */
  nop
  ba srpctl_leon3_fault_entry
  nop
  .size srpctl_leon3_reset, . - srpctl_leon3_reset

/* Save window CWP-1 (the oldest, invalid's neighbour) to its frame; the trap window is the invalid one. */
window_overflow:
  mov %wim, %l3
  mov %g1, %l7
  srl %l3, 1, %g1                 /* WIM rotated right by one: the next invalid window */
  sll %l3, NWINDOWS - 1, %l4
  or %l4, %g1, %g1
  save                            /* into the window to spill */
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
  restore                         /* back to the trap window */
  mov %l7, %g1
  jmp %l1                         /* re-execute the save */
  rett %l2

/* Fill window CWP+2 (the restore's target, two above the trap window) from its frame. */
window_underflow:
  mov %wim, %l3
  sll %l3, 1, %l4                 /* WIM rotated left by one */
  srl %l3, NWINDOWS - 1, %l5
  or %l5, %l4, %l5
  mov %l5, %wim
  nop; nop; nop
  restore
  restore                         /* into the window to fill */
  ldd [%sp + 0], %l0
  ldd [%sp + 8], %l2
  ldd [%sp + 16], %l4
  ldd [%sp + 24], %l6
  ldd [%sp + 32], %i0
  ldd [%sp + 40], %i2
  ldd [%sp + 48], %i4
  ldd [%sp + 56], %i6
  save
  save                            /* back to the trap window */
  jmp %l1                         /* re-execute the restore */
  rett %l2

/* Any other trap: traps stay disabled (a second trap now is error mode, which QEMU reports by aborting: a
 * run without a status, which leon3_run.py fails). No window is invalid any more, so the C++ below cannot
 * trap on save/restore; it runs on a stack of its own above the program's (leon3.ld). %l0 = PSR at the
 * trap, whose tt field the handler prints. */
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

/* srpctl_leon3_shutdown(): ends the emulation (see the top). On silicon the processor enters error mode
 * and, with the watchdog or a debug unit, resets or halts. */
  .global srpctl_leon3_shutdown
  .type srpctl_leon3_shutdown, #function
srpctl_leon3_shutdown:
  rd %psr, %g1
  andn %g1, PSR_ET, %g1
  wr %g1, %psr
  nop; nop; nop
  ta 0
1:
  ba 1b
  nop
  .size srpctl_leon3_shutdown, . - srpctl_leon3_shutdown

  .section .rodata
  .align 4
srpctl_leon3_zero:
  .word 0

  .section .note.GNU-stack, "", @progbits
