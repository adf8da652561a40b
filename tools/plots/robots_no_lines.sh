#!/usr/bin/env bash
# tools/plots/robots_no_lines.sh TURF CLEAN_CORPUS OUT: the robot_ahead frames
# of the clean corpus rendered again without the painted lines (`turf render
# --no-lines`, each with its corpus frame's seed and the scene of
# src/sim/corpus.cpp: observer (-800, 0, 0), posture forward2, roll 0, the
# robot at x = -800 + d + 12.5 facing it, blue when d is a multiple of 200),
# written as a corpus `turf robots-experiment --corpus OUT` reads. A
# diagnostic of what the halfway line costs (docs/accuracy.md); run by
# `make accuracy`.
set -euo pipefail
turf=$1 corpus=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
frames=""
for d in 100 200 300 400 500 600 700 800 900 1000; do
  team=red
  if ((d % 200 == 0)); then team=blue; fi
  x=$(awk -v d="$d" 'BEGIN { print -800 + d + 12.5 }')
  for t in -35 -25 -15 -5 5 15; do
    for p in -30 -20 -10 0 10 20 30; do
      name=$(printf 'robot_d%04d_t%+03d_p%+03d' "$d" "$t" "$p")
      seed=$(jq .seed "$corpus/$name.json")
      "$turf" render --pose -800,0,0 --tilt "$t" --pan "$p" --roll 0 --posture forward2 \
        --robot "$x,0,180,$team" --clean --no-lines --seed "$seed" -o "$out/$name.pam" > /dev/null
      params="{\"tilt_deg\":$t,\"pan_deg\":$p,\"distance_mm\":$d}"
      jq -c --argjson p "$params" '. + {scenario: "robot_ahead", params: $p}' "$out/$name.json" > "$out/$name.tmp"
      mv "$out/$name.tmp" "$out/$name.json"
      frames+="{\"name\":\"$name\",\"scenario\":\"robot_ahead\",\"params\":$params},"
    done
  done
done
printf '{"seed":1,"settings":{"y_noise":0},"frames":[%s]}\n' "${frames%,}" > "$out/index.json"
