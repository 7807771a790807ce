#!/bin/sh
# run_qemu.sh QEMU ELF: run a bare-metal test image on the emulated Cortex-M4F
# (mps2-an386) with semihosting; its exit status is the image's main() result.
# Exit 77 (skipped) when qemu-system-arm is missing.
qemu=$1 elf=$2
if [ -z "$qemu" ] || ! command -v "$qemu" > /dev/null 2>&1; then
    echo "run_qemu: qemu-system-arm not found: skipped"
    exit 77
fi
# timeout: a hung guest (a fault loop without semihosting) never exits by itself
exec timeout 240 "$qemu" -M mps2-an386 -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$elf"
