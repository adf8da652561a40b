#!/usr/bin/env bash
# The tables of docs/experiments.md from the results of `make experiments`
# (DIR/*/results.json), as markdown on stdout and in DIR/tables.md.
set -euo pipefail
dir=$1
# field FILE KEY: a number (or null) of the results' JSON.
field() { grep -o "\"$2\":[^,}]*" "$1" | tail -1 | cut -d: -f2; }
fmt() { awk -v v="$1" -v d="$2" -v pct="${3:-}" 'BEGIN {
  if (v == "null" || v == "") { print "-"; exit }
  if (pct != "") printf "%.*f%%\n", d, 100 * v; else printf "%.*f\n", d, v }'; }
{
  echo "### return (Table 6.3, Fig. 5.20)"
  echo
  echo "| observe | condition | runs | mean e_X [mm] | sd e_X | mean abs e_X | within +-50 mm | worst abs e_X | mean t_G [s] | line confusions |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  for m in model frames; do for c in dead-reckoning landmarks lines both; do for n in 10 500; do
    f=$dir/return-$c-$m-$n/results.json
    [ -f "$f" ] || continue
    echo "| $m | $c | $n | $(fmt "$(field "$f" mean_e_x_mm)" 0) | $(fmt "$(field "$f" sd_e_x_mm)" 0) |" \
      "$(fmt "$(field "$f" mean_abs_e_x_mm)" 0) | $(fmt "$(field "$f" within_50_mm)" 0 pct) |" \
      "$(fmt "$(field "$f" worst_abs_e_x_mm)" 0) | $(fmt "$(field "$f" mean_t_g_s)" 1) | $(field "$f" confusions) |"
  done; done; done
  echo
  echo "### line confusion (walls/lines, 500 runs)"
  echo
  echo "| observe | kinds | line reset | line gate | mean abs e_X [mm] | within +-50 mm | runs off > 300 mm | worst abs e_X | confusions |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for d in "$dir"/return-lines-*-500*; do
    f=$d/results.json
    [ -f "$f" ] || continue
    over=$(grep -o '"e_x_mm":[^,}]*' "$f" | cut -d: -f2 | awk '$1 > 300 || $1 < -300' | wc -l)
    obs=$(grep -o '"observe":"[a-z]*"' "$f" | cut -d'"' -f4)
    kinds=$(grep -o '"kinds":"[a-z]*"' "$f" | cut -d'"' -f4)
    [ "$obs" = frames ] && kinds="the wall/line step's"
    echo "| $obs | $kinds |" \
      "$(grep -o '"line_reset":"[a-z]*"' "$f" | cut -d'"' -f4) | $(fmt "$(field "$f" line_gate_mm)" 0) |" \
      "$(fmt "$(field "$f" mean_abs_e_x_mm)" 0) | $(fmt "$(field "$f" within_50_mm)" 0 pct) | $over |" \
      "$(fmt "$(field "$f" worst_abs_e_x_mm)" 0) | $(field "$f" confusions) |"
  done
  echo
  echo "### avoidance (Tables 6.1, 6.2)"
  echo
  echo "| task | observe | minutes | encounters | avoided | share |"
  echo "|---|---|---|---|---|---|"
  for t in avoid-lines avoid-robots; do for m in model frames; do
    f=$dir/$t-$m/results.json
    [ -f "$f" ] || continue
    if [ $t = avoid-lines ]; then
      enc=$(grep -o '"total":[0-9]*' "$f" | head -1 | cut -d: -f2); av=$(grep -o '"total":[0-9]*' "$f" | tail -1 | cut -d: -f2)
      enc="$enc (lines $(grep -o '"lines":[0-9]*' "$f" | head -1 | cut -d: -f2), walls $(grep -o '"walls":[0-9]*' "$f" | head -1 | cut -d: -f2))"
    else
      enc=$(field "$f" encounters); av=$(field "$f" avoided)
    fi
    echo "| $t | $m | $(fmt "$(field "$f" minutes)" 0) | $enc | $av | $(fmt "$(field "$f" share_avoided)" 0 pct) |"
  done; done
} | tee "$dir/tables.md"
