# Check a vtsim CSV stream, independently of the apps' CSV code:
#   awk -F, -v dt=1e-4 -v v=83.333333333333333 -f rows.awk OUT.csv
# Every row has the header's field count and only finite numbers; if the
# output has t_s, it is k dt for k = 0, 1, ... (dt given); if it has x_m and
# t_s, x_m - x_m(0) = v t_s (v given).  Prints "rows N" (data rows) or a
# FAIL line and exits 1.
function fail(msg) { print "FAIL line " NR ": " msg; bad = 1; exit 1 }
function abs(a) { return a < 0 ? -a : a }
NR == 1 {
    nf = NF
    for (i = 1; i <= NF; i++) { if ($i == "t_s") it = i; if ($i == "x_m") ix = i }
    next
}
{
    if (NF != nf) fail(NF " fields, the header has " nf)
    for (i = 1; i <= NF; i++)
        if ($i !~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/) fail("not a number: " $i)
    k = NR - 2
    if (it && dt != "" && abs($it - k * dt) > 1e-9 * dt * (k + 1)) fail("t_s = " $it ", want " k * dt)
    if (NR == 2 && ix) x0 = $ix
    if (it && ix && v != "" && abs($ix - x0 - v * $it) > 1e-9 * (1 + abs($ix))) fail("x_m = " $ix " at t_s = " $it)
    rows++
}
END {
    if (bad) exit 1
    if (NR == 0) { print "FAIL: no output"; exit 1 }
    print "rows " rows + 0
}
