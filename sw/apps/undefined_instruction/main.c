/* Executes a permanently undefined instruction: the BSP's synchronous
 * exception handler must print ESR/ELR/FAR (exception class 0x00) and exit
 * with BSP_EXIT_EXCEPTION. */
#include <stdio.h>

int main(void)
{
    printf("undefined_instruction: executing UDF\n");
    __asm__ volatile("udf #0");
    printf("undefined_instruction: still running (the UDF did not trap)\n");
    return 1;
}
