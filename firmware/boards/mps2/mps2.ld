/* Memory map of the Arm MPS2 FPGA images as QEMU models them (mps2-an386: Cortex-M4F,
 * mps2-an500: Cortex-M7): SSRAM1 at 0x00000000 holds code and constants, SSRAM2/3 at 0x20000000 data
 * and stack. 256 KiB of RAM is far more than any control step needs; overflow is a link error. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 256K
}

INCLUDE sections.ld
