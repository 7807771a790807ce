/* vtplot -- placeholder until the program lands (issue 6). */
#include <stdio.h>

int main(void)
{
    fputs("vtplot: not built yet\n", stderr);
    return 70;
}
