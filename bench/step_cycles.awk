# What the cycle reports of the per-frame steps share (bench/robots_cycles,
# bench/landmarks_cycles): the scripts put this file's text after
# bench/cycle_stats.awk and before their own program, which reads the count
# file (nframes, nfound), the measured frames' indices (frame[1..nmeasured])
# and the per-call file (read_call on each line after its header), and
# defines
#   group(k)        the group of the k-th measured frame (what the step found there)
#   calls(stage, k) how many calls of `stage` the k-th measured frame makes
# `stages` is the step's function first, then the stages it calls.

# One line of the per-call file (function call insns cycles non_vr4300).
function read_call(    f) { f = $1; sub(/^turf::/, "", f); n[f]++; cyc[f, n[f]] = $4 }

# Each measured call to its frame, in call order: gv[stage, g, 1..gn[stage, g]]
# the calls in group g, pf[stage, k] the k-th frame's cycles, frames_in[g],
# maxg; `width`, the tables' first column. Exits 1 when the per-call file
# holds another number of calls.
function assign(script, stages,    st, ns, i, j, k, g, m, c, per) {
  ns = split(stages, st, " ")
  width = length("(" st[1] " itself)"); if (width < 24) width = 24
  maxg = 0
  for (k = 1; k <= nmeasured; ++k) {
    g = group(k); if (g > maxg) maxg = g
    frames_in[g]++
    for (i = 1; i <= ns; ++i) {
      per = calls(st[i], k)
      for (j = 0; j < per; ++j) { c = ++used[st[i]]; m = ++gn[st[i], g]; gv[st[i], g, m] = cyc[st[i], c]; pf[st[i], k] += cyc[st[i], c] }
    }
  }
  for (i = 1; i <= ns; ++i) {
    if (used[st[i]] != n[st[i]]) {
      printf "%s: %d calls of turf::%s measured, %d expected\n", script, n[st[i]], st[i], used[st[i]] > "/dev/stderr"
      exit 1
    }
  }
}

# "frames: ..." (no newline): which frames were measured.
function frames_line(stride, what) {
  if (stride == 1) printf "frames: all %d corpus frames (%d in which the core finds %s)", nframes, nfound, what
  else printf "frames: %d of the %d corpus frames: every %dth (%d) and every one in which the core finds %s (%d)",
    nmeasured, nframes, stride, int((nframes + stride - 1) / stride), what, nfound
}

function table_header() { printf "%-" width "s %6s %10s %10s %10s\n", "function", "calls", "median", "worst", "median time" }

# Group g's table: per stage its calls, median, worst and median time; then
# what the step does besides its stages, per frame.
function group_table(g, stages,    st, ns, i, k, m, mm, v, r, row) {
  ns = split(stages, st, " ")
  row = "%-" width "s %6d %10s %10s %10s\n"
  for (i = 1; i <= ns; ++i) {
    m = gn[st[i], g]
    if (m == 0) { printf "%-" width "s %6d %10s %10s\n", st[i], 0, "-", "-"; continue }
    for (k = 1; k <= m; ++k) v[k] = gv[st[i], g, k]
    mm = med(v, m); printf row, st[i], m, num(mm), num(worst(v, m)), ms(mm)
  }
  m = 0
  for (k = 1; k <= nmeasured; ++k) {
    if (group(k) != g) continue
    r = pf[st[1], k]; for (i = 2; i <= ns; ++i) r -= pf[st[i], k]
    v[++m] = r
  }
  mm = med(v, m); printf row, "(" st[1] " itself)", m, num(mm), num(worst(v, m)), ms(mm)
}

# The step's cycles a frame in group g (g < 0: every measured frame) into
# v[1..m]; returns m, and sets nover to how many are over `limit`.
function step_frames(step, g, limit, v,    k, m) {
  m = 0; nover = 0
  for (k = 1; k <= nmeasured; ++k) {
    if (g >= 0 && group(k) != g) continue
    v[++m] = pf[step, k]; if (v[m] > limit) ++nover
  }
  return m
}
