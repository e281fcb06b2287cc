/* Prints its command line as main() got it, one argument per line in
 * brackets so blanks and empty arguments show: "argv[1] = [a b]". Exit 0. */
#include <stdio.h>

int main(int argc, char **argv)
{
    printf("argc = %d\n", argc);
    for (int i = 0; i < argc; i++)
        printf("argv[%d] = [%s]\n", i, argv[i]);
    return argv[argc] == NULL ? 0 : 1;
}
