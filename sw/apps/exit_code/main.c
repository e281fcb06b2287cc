/* Exits through exit() with a status the tests look for. */
#include <stdio.h>
#include <stdlib.h>

#define EXIT_CODE_VALUE 42

int main(void)
{
    printf("exit_code: exiting with %d\n", EXIT_CODE_VALUE);
    exit(EXIT_CODE_VALUE);
}
