#!/bin/sh
# standard input: no operand or '-'; errors name <stdin>
. "$CASE_DIR/xml.inc"
need_xmllint
printf 'x_m,a_m_s2\n0,1\n1,2\n' | vtplot > a.svg; echo "exit $?"
printf 'x_m,a_m_s2\n0,1\n1,2\n' | vtplot - > b.svg; echo "exit $?"
cmp a.svg b.svg && echo same
echo "panels: $(panels a.svg)"
printf 'x_m,a_m_s2\n0,1\n1,x\n' | vtplot; echo "exit $?"
