# tools/pool.sh: run a campaign's independent tasks on every core, with one
# progress line (sourced by the campaign scripts of tools/).
#
#   pool_run JOBS LABEL LOG_DIR < TASKS
#
# TASKS: one task a line, "NAME<TAB>COMMAND"; COMMAND runs under bash with
# its stdout in LOG_DIR/NAME.out and its stderr in LOG_DIR/NAME.err. At most
# JOBS run at once, in the order given (put the longest first). The results
# do not depend on JOBS: each task writes only its own files. Prints
# "\rLABEL: K of N done (running: ...)" on stderr as tasks finish, and fails
# (status 1, naming the tasks and their stderr) when any task fails.

pool_run() {
  local jobs=$1 label=$2 logs=$3
  mkdir -p "$logs"
  local names=() commands=() line
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    names+=("${line%%$'\t'*}")
    commands+=("${line#*$'\t'}")
  done
  local n=${#names[@]} next=0 done=0 failed=()
  declare -A running=()  # pid -> task index
  pool_progress() {
    local now=()
    for pid in "${!running[@]}"; do now+=("${names[${running[$pid]}]}"); done
    printf '\r%-100.100s' "$label: $done of $n done${now:+ (running: ${now[*]})}" >&2
  }
  while [ $done -lt $n ]; do
    while [ ${#running[@]} -lt "$jobs" ] && [ $next -lt $n ]; do
      bash -c "${commands[$next]}" > "$logs/${names[$next]}.out" 2> "$logs/${names[$next]}.err" &
      running[$!]=$next
      next=$((next + 1))
    done
    pool_progress
    local pid= status=0
    wait -n -p pid || status=$?  # (the caller may run under set -e)
    [ "$status" -eq 0 ] || failed+=("${names[${running[$pid]}]}")
    unset "running[$pid]"
    done=$((done + 1))
  done
  pool_progress
  echo >&2
  local f
  for f in "${failed[@]}"; do
    echo "$label: $f failed:" >&2
    tail -5 "$logs/$f.err" "$logs/$f.out" >&2
  done
  [ ${#failed[@]} -eq 0 ]
}
