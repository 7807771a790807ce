/* Memory map of the QEMU mps2-an386 board (Cortex-M4F): 4 MiB code memory at
 * 0, 4 MiB SRAM at 0x20000000.  QEMU loads each segment at its load address
 * and takes SP and PC from the vector table at 0. */
ENTRY(Reset_Handler)

MEMORY {
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS {
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  .init_array : {
    __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
  } > FLASH
  .fini_array : {
    __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
  } > FLASH
  _sidata = LOADADDR(.data);
  .data : {
    . = ALIGN(8); _sdata = .;
    *(.data .data.*)
    . = ALIGN(8); _edata = .;
  } > RAM AT > FLASH
  .bss (NOLOAD) : {
    . = ALIGN(8); _sbss = .; __bss_start__ = .;
    *(.bss .bss.*) *(COMMON)
    . = ALIGN(8); _ebss = .; __bss_end__ = .;
  } > RAM
  /* newlib's _sbrk grows the heap from end (rdimon's printf may allocate) */
  . = ALIGN(8);
  end = .; __end__ = .;
  _estack = ORIGIN(RAM) + LENGTH(RAM);
  ASSERT(_estack - end >= 64K, "less than 64 KiB left for heap and stack")
}
