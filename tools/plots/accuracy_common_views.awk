# Exp. 1 on the views both rule sets see (docs/accuracy.md): reads the
# observation CSVs of `turf lines-experiment exp1 --observations FILE` for the
# default rules, then the thesis's rules, and prints, per rule set, the
# line-centre error and zeta of the segments matched to penalty line 1 (j 9)
# in the views where both found it. Run by `make accuracy`:
#   awk -F, -v corpus=NAME -f tools/plots/accuracy_common_views.awk DEFAULT.csv THESIS.csv
# Columns: 1 frame, 7 matched, 8 j, 14 zeta_error_deg, 16 centre_error_mm.
FNR == 1 { f++; next }
$7 == 1 && $8 == 9 { seen[f, $1] = 1; n[f]++; frame[f, n[f]] = $1; e[f, n[f]] = $16; z[f, n[f]] = $14 }
END {
  for (k = 1; k <= 2; k++) {
    m = s = ss = zs = zz = 0
    for (i = 1; i <= n[k]; i++) {
      if (!seen[1, frame[k, i]] || !seen[2, frame[k, i]]) continue
      m++; s += e[k, i]; ss += e[k, i] ^ 2; zs += z[k, i]; zz += z[k, i] ^ 2
    }
    printf "%s, %s rules: %d segments in the views both rule sets see: centre error mean %.1f mm, sd %.1f mm; zeta error sd %.2f deg\n",
      corpus, k == 1 ? "default" : "thesis", m, s / m, sqrt((ss - s * s / m) / (m - 1)), sqrt((zz - zs * zs / m) / (m - 1))
  }
}
