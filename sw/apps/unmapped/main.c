/* Reads an address that no component of the config decodes. */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>

/* In zu9eg, DDR ends at 0x80000000 and the PL window starts at 0xA0000000:
 * nothing is mapped in between. */
#define UNMAPPED_ADDRESS 0x90000000u

int main(void)
{
    printf("unmapped: reading 0x%08x\n", UNMAPPED_ADDRESS);
    uint32_t value = *(volatile uint32_t *)(uintptr_t)UNMAPPED_ADDRESS;
    printf("unmapped: read 0x%08" PRIx32 " (the access should have failed)\n", value);
    return 1;
}
