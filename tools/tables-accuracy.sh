# The results tables of docs/accuracy.md (sourced by tools/tables), from the
# JSON of `make accuracy` (build/accuracy/NAME.json, tools/accuracy).

# ajson DIR NAME JQ: one jq query of DIR/NAME.json (raw, a line a result).
ajson() { jq -r "$3" "$1/$2.json"; }

# ------------------------------------------------------------------ walls and lines

table_exp1() {
  local dir=${1:-build/accuracy} run label
  header "corpus, rules" "j 9 in view" seen segments "lambda (centre) mean" sd "mean error" "zeta mean" sd unmatched \
    "field_toward_robot right"
  row "**thesis (robot)**" "" "" "" "**366**" "**14.0**" "**-34**" "**-27**" "**3.5**" "" ""
  for run in "exp1-corpus-default:noise, default" "exp1-corpus-thesis:noise, thesis rules" \
    "exp1-corpus-clean-default:clean, default" "exp1-corpus-clean-thesis:clean, thesis rules" \
    "exp1-corpus-default-actual-camera:noise, default, actual camera (diagnostic)"; do
    label=${run#*:}
    read -r view seen seg lm lsd ce zm zsd un right checked < <(ajson "$dir" "${run%%:*}" '.all |
      [.in_view, .seen, .matched, .lambda_mm.mean, .lambda_mm.sd, .centre_error_mm.mean, .zeta_deg.mean, .zeta_deg.sd,
       .unmatched, .field_toward_robot.line_near_or_base.right + .field_toward_robot.line_far.right,
       .field_toward_robot.line_near_or_base.checked + .field_toward_robot.line_far.checked] | map(tostring) | join(" ")')
    row "$label" "$view" "$seen" "$seg" "$(fmt 1 "$lm")" "$(fmt 1 "$lsd")" "$(fmt 1 "$ce")" "$(fmt 2 "$zm")" \
      "$(fmt 2 "$zsd")" "$un" "$right / $checked"
  done
}

# From tools/plots/accuracy_common_views.awk's lines (exp1-common-views.txt).
table_exp1_common_views() {
  local dir=${1:-build/accuracy} c
  header corpus "segments (default / thesis)" "centre error sd, default" "thesis rules" "zeta sd, default" "thesis rules"
  for c in corpus corpus-clean; do
    local d t
    d=$(grep "^$c, default rules:" "$dir/exp1-common-views.txt")
    t=$(grep "^$c, thesis rules:" "$dir/exp1-common-views.txt")
    field() { sed -E "s/.*$2/\\1/" <<< "$1"; }
    row "$([ $c = corpus ] && echo noise || echo clean)" \
      "$(field "$d" ': ([0-9]+) segments.*') / $(field "$t" ': ([0-9]+) segments.*')" \
      "$(field "$d" 'sd ([0-9.]+) mm;.*') mm" "$(field "$t" 'sd ([0-9.]+) mm;.*') mm" \
      "$(field "$d" 'zeta error sd ([0-9.]+) deg') deg" "$(field "$t" 'zeta error sd ([0-9.]+) deg') deg"
  done
}

table_exp2() {
  local dir=${1:-build/accuracy}
  header "distance [mm]" "in view" seen "lambda error mean" "lambda sd" "thesis sigma_lambda (4.3.12)" \
    "no threshold: lambda sd" "zeta mean" "zeta sd" "thesis sigma_zeta (4.3.13)" unmatched \
    "clean: seen, lambda error mean, lambda sd, zeta sd" "actual camera: lambda sd, zeta sd" \
    "thesis rules: seen, segments, lambda sd"
  local q='.distances[] | [.distance_mm, .in_view, .seen, .matched, .lambda_error_mm.mean, .lambda_mm.sd,
    .thesis_sigma_lambda_mm, .nearest_lambda_error_mm.sd, .zeta_deg.mean, .zeta_deg.sd, .thesis_sigma_zeta_deg,
    .unmatched] | map(tostring) | join(" ")'
  paste_runs "$dir" "$q" exp2-corpus-default exp2-corpus-clean-default exp2-corpus-default-actual-camera \
    exp2-corpus-thesis |
    while read -r d v s _ le ls sl nl zm zs sz u \
      _ _ cs _ cle cls _ _ _ czs _ _ _ _ _ _ _ als _ _ _ azs _ _ _ _ ts tm _ tls _; do
      row "$d" "$v" "$s" "$(fmt 1 "$le")" "$(fmt 1 "$ls")" "$(fmt 1 "$sl")" "$(fmt 1 "$nl")" "$(fmt 2 "$zm")" \
        "$(fmt 2 "$zs")" "$(fmt 2 "$sz")" "$u" "$cs, $(fmt 1 "$cle"), $(fmt 1 "$cls"), $(fmt 2 "$czs")" \
        "$(fmt 1 "$als"), $(fmt 2 "$azs")" "$ts, $tm, $(fmt 1 "$tls")"
    done
}

# Which line is it: every usable segment's kind by the truth's distance, the
# band rule (default) on both corpora and the thesis's rule on the noisy one.
table_kinds() {
  local dir=${1:-build/accuracy}
  header "truth distance [mm]" "noise, band rule: walls right / wrong / unknown" "painted lines" right wrong \
    unknown "thesis's rule: right, wrong, unknown" "clean, band rule: right, wrong, unknown"
  local q='(.bands + [.within_range + {from_mm: "up to", to_mm: 1500}]) | sort_by(if .from_mm == "up to" then 1499.5
    else .from_mm end)[] | [(if .from_mm == "up to" then "**up to 1500**" elif .to_mm == null then "> \(.from_mm)"
    else "\(.from_mm)-\(.to_mm)" end | gsub(" "; "_")), .wall.right, .wall.wrong, .wall.unknown, .line.right,
    .line.wrong, .line.unknown, .all.right, .all.wrong, .all.unknown, .all.total] | map(tostring) | join(" ")'
  paste_runs "$dir" "$q" kinds-corpus-default kinds-corpus-thesis kinds-corpus-clean-default |
    while read -r b wr ww wu lr lw lu r w u n _ _ _ _ _ _ _ tr tw tu tn _ _ _ _ _ _ _ cr cw cu cn; do
      share() { fmt 1 "$(awk -v a="$1" -v n="$2" 'BEGIN { print (n > 0 ? a / n : "") }')" pct; }
      row "${b//_/ }" "$wr / $ww / $wu" "$lr / $lw / $lu" "$(share "$r" "$n")" "$(share "$w" "$n")" \
        "$(share "$u" "$n")" "$(share "$tr" "$tn"), $(share "$tw" "$tn"), $(share "$tu" "$tn")" \
        "$(share "$cr" "$cn"), $(share "$cw" "$cn"), $(share "$cu" "$cn")"
    done
}

table_table51() {
  local dir=${1:-build/accuracy}
  header "d [mm]" "j 9 seen (thesis)" "j 9 visible" "seen while hidden" "other lines: segments (thesis)" unmatched \
    "lambda mean (thesis)" "lambda sd (thesis)" "zeta mean (thesis)" "zeta sd (thesis)" "seen >= 45"
  ajson "$dir" table51-corpus-default '.by_d[] | [(.d_mm // "none"), .seen, .thesis.seen, .visible,
    .seen_while_hidden, .matched_other_lines, .thesis.other_lines, .unmatched, .lambda_mm.mean, .thesis.lambda_mean_mm,
    .lambda_mm.sd, .thesis.lambda_sd_mm, .zeta_deg.mean, .thesis.zeta_mean_deg, .zeta_deg.sd, .thesis.zeta_sd_deg]
    | map(tostring) | join(" ")' |
    while read -r d s ts v h o to u lm tlm ls tls zm tzm zs tzs; do
      row "$d" "$s ($ts)" "$v" "$h" "$o ($to)" "$u" "$(fmt 0 "$lm") ($(fmt 0 "$tlm"))" "$(fmt 0 "$ls") ($(fmt 0 "$tls"))" \
        "$(fmt 1 "$zm") ($(fmt 1 "$tzm"))" "$(fmt 1 "$zs") ($(fmt 1 "$tzs"))" "$([ "$s" -ge 45 ] && echo met || echo missed)"
    done
}

table_table51_seen() {
  local dir=${1:-build/accuracy}
  header "d [mm]" thesis "noise, default" "noise, thesis rules" "clean, default" "clean, thesis rules" \
    "visible (noise / clean)"
  local q='.by_d[] | [(.d_mm // "none"), .thesis.seen, .seen, .visible] | map(tostring) | join(" ")'
  paste_runs "$dir" "$q" table51-corpus-default table51-corpus-thesis table51-corpus-clean-default \
    table51-corpus-clean-thesis |
    while read -r d t nd v _ _ nt _ _ _ cd cv _ _ ct _; do row "$d" "$t" "$nd" "$nt" "$cd" "$ct" "$v / $cv"; done
}

# ------------------------------------------------------------------ robots

# "a/b" of a within share.
of() { echo "$1/$2"; }
# "mean, sd", or "-" when there is none.
mean_sd() { if [ "$1" = null ] && [ "$2" = null ]; then echo -; else echo "$(fmt 1 "$1"), $(fmt 1 "$2")"; fi; }
# paste_runs DIR JQ RUNS...: the runs' rows side by side (a line each, the runs' fields in order).
paste_runs() {
  local dir=$1 q=$2 tmp run files=()
  shift 2
  tmp=$(mktemp -d)
  for run in "$@"; do
    ajson "$dir" "$run" "$q" > "$tmp/$run"
    files+=("$tmp/$run")
  done
  paste -d' ' "${files[@]}"
  rm -rf "$tmp"
}
share_pct() { awk -v a="$1" -v b="$2" 'BEGIN { if (b == 0) print "-"; else printf "%.1f %%\n", 100 * a / b }'; }

table_robots() {
  local dir=${1:-build/accuracy}
  header "distance [mm]" "truth [mm]" "robot in view" "contact in image" "robot found (contact in image)" \
    "found / nearer than" "pixel: measured mean, sd [mm]" "pixel: error mean, sd [mm], contact in image" \
    "pixel: within 10 %, of contact in image" "pixel: within 10 %, of found" "edge: measured mean, sd [mm]" \
    "edge: error mean, sd [mm], contact in image" "edge: within 10 %, of contact in image" "edge: within 10 %, of found"
  local q='(.distances[] | [.distance_mm, .truth_mm.mean, .robot_in_view, .contact_in_image, .robot_found,
    .robot_found_contact_in_image, .found_flag, .nearer_than, .measured_mm.mean, .measured_mm.sd,
    .error_contact_in_image_mm.mean, .error_contact_in_image_mm.sd, .within_10_percent_contact_in_image,
    .within_10_percent] | map(tostring) | join(" "))'
  paste_runs "$dir" "$q" robots-corpus-pixel robots-corpus-edge |
    while read -r d t v c f fc ff fn pm ps pe pes pwi pwf _ _ _ _ _ _ _ _ em es ee ees ewi ewf; do
      row "$d" "$(fmt 1 "$t")" "$v" "$c" "$f ($fc)" "$ff / $fn" "$(mean_sd "$pm" "$ps")" \
        "$(mean_sd "$pe" "$pes")" "$([ "$c" = 0 ] && echo - || of "$pwi" "$c")" "$(of "$pwf" "$f")" \
        "$(mean_sd "$em" "$es")" "$(mean_sd "$ee" "$ees")" \
        "$([ "$c" = 0 ] && echo - || of "$ewi" "$c")" "$(of "$ewf" "$f")"
    done
  local r='.range_200_1000 | [.robot_in_view, .contact_in_image, .robot_found, .robot_found_contact_in_image,
    .found_flag, .nearer_than, .error_contact_in_image_mm.mean, .error_contact_in_image_mm.sd,
    .within_10_percent_contact_in_image, .within_10_percent] | map(tostring) | join(" ")'
  read -r v c f fc ff fn pe pes pwi pwf _ _ _ _ _ _ ee ees ewi ewf < <(paste_runs "$dir" "$r" robots-corpus-pixel \
    robots-corpus-edge)
  row "**200..1000**" "" "$v" "$c" "$f ($fc)" "$ff / $fn" "" "$(fmt 1 "$pe"), $(fmt 1 "$pes")" \
    "**$pwi/$c ($(share_pct "$pwi" "$c"))**" "$pwf/$f ($(share_pct "$pwf" "$f"))" "" "$(fmt 1 "$ee"), $(fmt 1 "$ees")" \
    "**$ewi/$c ($(share_pct "$ewi" "$c"))**" "$ewf/$f ($(share_pct "$ewf" "$f"))"
}

# Views within 10 % of those with the contact in the image, every run.
ROBOT_RUNS="robots-corpus-pixel robots-corpus-edge robots-corpus-clean-pixel robots-corpus-clean-edge
  robots-corpus-pixel-actual-camera robots-corpus-edge-actual-camera robots-no-lines-pixel robots-no-lines-edge"

table_robots_conditions() {
  local dir=${1:-build/accuracy} run
  header "distance [mm]" "contact in image (noise / clean)" "noise, pixel" "noise, edge" "clean, pixel" "clean, edge" \
    "actual camera, pixel" "actual camera, edge" "no lines, pixel" "no lines, edge"
  local q='.distances[] | select(.distance_mm >= 200) | [.distance_mm, .contact_in_image,
    .within_10_percent_contact_in_image] | map(tostring) | join(" ")'
  # shellcheck disable=SC2086
  paste_runs "$dir" "$q" $ROBOT_RUNS | while read -r -a v; do
    row "${v[0]}" "${v[1]} / ${v[7]}" "${v[2]}" "${v[5]}" "${v[8]}" "${v[11]}" "${v[14]}" "${v[17]}" "${v[20]}" "${v[23]}"
  done
  local in_image=() within=() found=() found_in_image=() found_within=()
  for run in $ROBOT_RUNS; do
    read -r c w f fc wf < <(ajson "$dir" "$run" '.range_200_1000 | [.contact_in_image,
      .within_10_percent_contact_in_image, .robot_found, .robot_found_contact_in_image, .within_10_percent]
      | map(tostring) | join(" ")')
    in_image+=("$c") within+=("$w") found+=("$f") found_in_image+=("$fc") found_within+=("$wf")
  done
  local cells=() k
  for k in 0 1 2 3 4 5 6 7; do
    local cell="${within[$k]} ($(share_pct "${within[$k]}" "${in_image[$k]}"))"
    [ $k -lt 4 ] && cell="**$cell**"
    cells+=("$cell")
  done
  row "**200..1000**" "${in_image[0]} / ${in_image[2]}" "${cells[@]}"
  cells=()
  for k in 0 1 2 3 4 5 6 7; do cells+=("$(share_pct "${within[$k]}" "${found_in_image[$k]}" | sed 's/^100\.0 %/100 %/')"); done
  row "of the views with the robot found and the contact in the image (${found_in_image[0]} noise, ${found_in_image[2]} clean)" \
    "" "${cells[@]}"
  cells=()
  for k in 0 1 2 3 4 5 6 7; do cells+=("$(share_pct "${found_within[$k]}" "${found[$k]}" | sed 's/^100\.0 %/100 %/')"); done
  row "of the views with the robot found (${found[0]} noise, ${found[2]} clean)" "" "${cells[@]}"
}

table_robots_measured() {
  local dir=${1:-build/accuracy} run
  header "distance [mm]" "clean, pixel: measured" "clean, edge: measured" "clean, pixel" "clean, edge" \
    "actual camera, pixel" "actual camera, edge" "no lines, pixel" "no lines, edge"
  local q='.distances[] | [.distance_mm, .measured_mm.mean, .measured_mm.sd, .error_contact_in_image_mm.mean,
    .error_contact_in_image_mm.sd] | map(tostring) | join(" ")'
  paste_runs "$dir" "$q" robots-corpus-clean-pixel robots-corpus-clean-edge robots-corpus-pixel-actual-camera \
    robots-corpus-edge-actual-camera robots-no-lines-pixel robots-no-lines-edge | while read -r -a v; do
    local cells=("$(mean_sd "${v[1]}" "${v[2]}")" "$(mean_sd "${v[6]}" "${v[7]}")") k
    for k in 0 1 2 3 4 5; do cells+=("$(mean_sd "${v[$((5 * k + 3))]}" "${v[$((5 * k + 4))]}")"); done
    row "${v[0]}" "${cells[@]}"
  done
}

# ------------------------------------------------------------------ landmarks

# The rows of a landmarks run: each band, then 400-1800 and all (label first).
LANDMARK_ROWS='([.bands[] | {label: (if .to_mm == null then "\(.from_mm)+" else "\(.from_mm)-\(.to_mm)" end)} + .]
  + [{label: "**400-1800**"} + .range_400_1800, {label: "all"} + .all])[]'
# "a/b (p %)", "-" when b is 0.
of_pct() { if [ "$2" = 0 ]; then echo -; else echo "$1/$2 ($(share_pct "$1" "$2"))"; fi; }
# "x, y" with DECIMALS each.
pair() { echo "$(fmt "$1" "$2"), $(fmt "$1" "$3")"; }

table_landmarks() {
  local dir=${1:-build/accuracy}
  header "distance [mm]" "pillars in view" found "right identity, of found" "bearing error median, p95 [deg]" \
    "distance error median abs, mean [%]" "within 10 %, of in view" "within 10 %, of found" "not found: why" \
    "clean: in view, found" "clean: bearing median, p95 [deg]" "clean: distance median abs, mean [%]" \
    "clean: within 10 %, of in view"
  local q="$LANDMARK_ROWS"' | [.label, .pillars_in_view, .found, .right_identity, .bearing_error_deg.median_abs,
    .bearing_error_deg.p95_abs, .distance_error_percent.median_abs, .distance_error_percent.mean, .within_10_percent,
    (.not_found | to_entries | map("\(.key) \(.value)") | join(", ") | if . == "" then "-" else gsub(" "; "~") end)]
    | map(tostring) | join(" ")'
  paste_runs "$dir" "$q" landmarks-corpus landmarks-corpus-clean |
    while read -r l v f r bm bp dm de w why _ cv cf _ cbm cbp cdm cde cw _; do
      row "$l" "$v" "$(of_pct "$f" "$v")" "$(of_pct "$r" "$f")" "$(pair 2 "$bm" "$bp")" "$(pair 1 "$dm" "$de")" \
        "$(of_pct "$w" "$v")" "$(of_pct "$w" "$f")" "${why//\~/ }" "$cv, $cf" "$(pair 2 "$cbm" "$cbp")" \
        "$(pair 1 "$cdm" "$cde")" "$(of_pct "$cw" "$cv")"
    done
}

table_landmarks_goals() {
  local dir=${1:-build/accuracy}
  header "goal (issue; 400-1800 mm but the last two)" "noise: measured" met "clean: measured" met
  local q='.goals | to_entries[] | [.value.goal, .value.measured, (if .value.met then "met" else "**missed**" end)]
    | join("\t")'
  paste -d'\t' <(ajson "$dir" landmarks-corpus "$q") <(ajson "$dir" landmarks-corpus-clean "$q") |
    while IFS=$'\t' read -r g m ok _ cm cok; do row "$g" "$m" "$ok" "$cm" "$cok"; done
}

table_landmarks_readings() {
  local dir=${1:-build/accuracy} run label
  header run sightings usable "at a pillar in view" "not in view" false "frames with no pillar in the image" \
    "of them reporting one" "unusable sightings"
  for run in "landmarks-corpus:noise" "landmarks-corpus-clean:clean" \
    "landmarks-corpus-actual-camera:noise, actual camera (diagnostic)"; do
    label=${run#*:}
    read -r s u a n fa fw fr why < <(ajson "$dir" "${run%%:*}" '.readings | [.sightings, .usable,
      .at_pillar_in_view, .not_in_view, .false_readings, .frames_without_pillars, .frames_without_pillars_reporting,
      (.unusable | to_entries | map("\(.key) \(.value)") | join(", ") | gsub(" "; "~"))] | map(tostring) | join(" ")')
    row "$label" "$s" "$u" "$a" "$(of_pct "$n" "$u")" "$(of_pct "$fa" "$u")" "$fw" "$fr" "${why//\~/ }"
  done
}

table_landmarks_rules() {
  local dir=${1:-build/accuracy}
  local rules=(height boundary width centres) columns=() k r
  for k in noise "actual camera" clean; do
    for r in "${rules[@]}"; do columns+=("$k: $r"); done
  done
  header "distance [mm]" "sightings (noise / actual camera / clean)" "${columns[@]}"
  local q="$LANDMARK_ROWS"' | [.label, .rules.compared'
  for r in "${rules[@]}"; do q+=", .rules.$r.median_abs_percent, .rules.$r.p90_abs_percent"; done
  q+='] | map(tostring) | join(" ")'
  local n=$((2 + 2 * ${#rules[@]}))  # fields a run: the label, the count, then median and p90 a rule
  paste_runs "$dir" "$q" landmarks-corpus landmarks-corpus-actual-camera landmarks-corpus-clean | while read -r -a v; do
    [ "${v[1]}" = 0 ] && [ "${v[$((1 + n))]}" = 0 ] && [ "${v[$((1 + 2 * n))]}" = 0 ] && continue
    local cells=("${v[0]}" "${v[1]} / ${v[$((1 + n))]} / ${v[$((1 + 2 * n))]}")
    for k in 0 "$n" $((2 * n)); do
      for ((r = 2; r < n; r += 2)); do cells+=("$(pair 1 "${v[$((k + r))]}" "${v[$((k + r + 1))]}")"); done
    done
    row "${cells[@]}"
  done
}
