#!/bin/sh
# The seed's five peaks (single and bi-harmonic, 150..350 km/h) fitted in
# fit-only mode, against the seed's published c V^b + d: 5.771e-5 V^2.048
# + 0.07163 and 1.025e-4 V^2.051 + 0.1248.  Asserted: c within 0.1 %, b
# within 0.001, d within 1e-4 of the published values, and the fitted
# curve through the five points within 0.5 %.
cat > seed.csv << 'END'
V_km_h,single_max_m_s2,bi_max_m_s2
150,1.7146,3.0892
200,3.0499,5.4995
250,4.7692,8.6082
300,6.8719,12.4192
350,9.4209,17.0286
END
vtsweep --fit power seed.csv > fit.csv
echo "exit $?"
head -n 1 fit.csv
awk -F, 'NR == FNR { if (FNR > 1) { V[FNR] = $1; y[2, FNR] = $2; y[3, FNR] = $3 }; next }
FNR == 1 { next }
{
    k = FNR; c = $3; b = $5; d = $7
    pc = k == 2 ? 5.771e-5 : 1.025e-4; pb = k == 2 ? 2.048 : 2.051; pd = k == 2 ? 0.07163 : 0.1248
    printf "%s: n %d c %.4g b %.4g d %.4g r2 %.6f\n", $1, $2, c, b, d, $10
    rc = c / pc - 1; db = b - pb; dd = d - pd
    printf "  vs seed: c %+.2e rel, b %+.1e, d %+.1e: %s\n", rc, db, dd,
        (rc < 1e-3 && rc > -1e-3 && db < 1e-3 && db > -1e-3 && dd < 1e-4 && dd > -1e-4) ? "ok" : "FAIL"
    w = 0
    for (i = 2; i <= 6; i++) { e = (c * V[i] ^ b + d) / y[k, i] - 1; if (e < 0) e = -e; if (e > w) w = e }
    printf "  curve vs points: worst %.2f %%: %s\n", 100 * w, w < 0.005 ? "ok" : "FAIL"
}' seed.csv fit.csv
