# What bench/robots_cycles and bench/landmarks_cycles share (sourced, bash):
# step_cycles MODE HARNESS PACK STRIDE DIR STAGE... runs the cycle harness's
# MODE_count untraced over every frame of the pack (DIR/count: "INDEX FOUND
# ..." a frame), then MODE traced by toolchain/cycles with each turf::STAGE
# measured (per call: DIR/core) over every STRIDE-th frame and every one in
# which the core finds something (FOUND > 0; their indices in DIR/frames, in
# index order).
step_cycles() {
  local bench mode=$1 harness=$2 pack=$3 stride=$4 dir=$5 s
  bench=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  shift 5
  local args=()
  for s in "$@"; do args+=(--function "turf::$s"); done
  "$bench/../toolchain/qemu-run" mipsel "$harness" "${mode}_count" "$pack" 1 >"$dir/count"
  awk -v s="$stride" '$1 % s == 0 || $2 > 0 { print $1 }' "$dir/count" >"$dir/frames"
  "$bench/../toolchain/cycles" --format tsv --per-call "$dir/core" "${args[@]}" -- "$harness" "$mode" "$pack" \
    "@$dir/frames" >/dev/null
}
