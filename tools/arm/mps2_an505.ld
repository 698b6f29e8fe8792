/* Memory map of the runner on QEMU's mps2-an505 (Cortex-M33, Secure state):
 * code and constants in ZBT SSRAM1 at its Secure alias 0x10000000 (QEMU
 * boots from VTOR_S = 0x10000000), .data/.bss/stack in SSRAM2/3 at their
 * Secure alias 0x38000000. .data is copied from its load image in SSRAM1
 * by the startup code, as it would be from flash. */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x10000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x38000000, LENGTH = 4M
}

ENTRY(reset_handler)

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > CODE

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    end = __bss_end; /* newlib's notion of the heap start (unused) */
}
