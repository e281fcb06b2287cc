/* Never exits: the VP's --max-time must stop it. */
#include <stdio.h>

int main(void)
{
    printf("endless: looping forever\n");
    for (;;)
        __asm__ volatile("" ::: "memory");
}
