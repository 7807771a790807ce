/* Minimal Cortex-M4F start-up for the QEMU test firmware: vector table,
 * FPU on, .data/.bss set up, newlib semihosting (rdimon) initialised, then
 * exit(main()).  exit() ends QEMU through semihosting SYS_EXIT_EXTENDED,
 * so main's return value is QEMU's exit status.  A fault prints a line on
 * the host's stderr and exits with status 1. */
#include <stdint.h>
#include <stdlib.h>

int main(void);
void initialise_monitor_handles(void);
void Reset_Handler(void);
void Fault_Handler(void);
void _init(void);
void _fini(void);

extern uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];

/* -nostartfiles drops crti/crtn: newlib's __libc_init_array and exit()
 * still call these */
void
_init(void)
{
}
void
_fini(void)
{
}

static void
semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
}

void
Fault_Handler(void)
{
    static const uint32_t stopped[2] = {0x20023u, 1u}; /* ADP_Stopped_RunTimeErrorUnknown */
    semihost(0x04u, "FAULT: unexpected exception\n");  /* SYS_WRITE0 */
    semihost(0x20u, stopped);                          /* SYS_EXIT_EXTENDED */
    for (;;) {
    }
}

void
Reset_Handler(void)
{
    /* CPACR: full access to CP10/CP11 (the FPU) before any float code */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    for (uint32_t *s = _sidata, *d = _sdata; d < _edata;)
        *d++ = *s++;
    for (uint32_t *d = _sbss; d < _ebss;)
        *d++ = 0;
    initialise_monitor_handles();
    exit(main());
}

typedef void (*vector)(void);
__attribute__((section(".vectors"), used)) static const vector vectors[16] = {
    (vector)(uintptr_t)_estack,
    Reset_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler,
    Fault_Handler, /* NMI..Usage */
    0,
    0,
    0,
    0,
    Fault_Handler,
    Fault_Handler,
    0,
    Fault_Handler,
    Fault_Handler, /* SVC, Debug, -, PendSV, SysTick */
};
