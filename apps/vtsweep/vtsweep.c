/* vtsweep -- placeholder until the program lands (issue 6). */
#include <stdio.h>

int main(void)
{
    fputs("vtsweep: not built yet\n", stderr);
    return 70;
}
