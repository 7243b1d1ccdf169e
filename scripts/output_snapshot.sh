#!/usr/bin/env bash
# Writes the outputs a refactoring must leave byte-identical into OUTDIR, from the CLI binary CLI:
# `motions` of every embedded hull (config/*.yaml but node.yaml) by every built-in method at
# U = 0 and 4 m/s, drift 0 and 5 deg, headings 90/150/180 deg (default frequencies, a coarse
# set, and --resolved-only), the refusals of drift angles outside |beta| < 90 deg, `sections`
# (and their contours) at drift 0, 5 and 90 deg, and `section` solves of some of those contours.
# Compare two snapshots with `diff -r A B` (DEVELOPERS.md, "Refactoring").
#   scripts/output_snapshot.sh CLI OUTDIR
set -uo pipefail
CLI=$1; OUT=$2
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mkdir -p "$OUT"
run() {  # run NAME ARGS...: stdout and stderr of the CLI, then its exit status, into OUT/NAME
  local name=$1; shift
  "$CLI" "$@" > "$OUT/$name" 2>&1
  echo "rc=$?" >> "$OUT/$name"
}
for hull_file in "$ROOT"/config/*.yaml; do
  h=$(basename "$hull_file" .yaml)
  [ "$h" = node ] && continue
  for m in strip asm drift_correction; do
    common=(--hull "$hull_file" --method "$m" --speed 0,4 --drift-deg 0,5 --heading-deg 90,150,180 --no-cache)
    run "motions_${h}_${m}.csv" motions "${common[@]}"
    run "motions_resolved_${h}_${m}.csv" motions "${common[@]}" --resolved-only --omega 0.2:1.6:0.05
    run "motions_coarse_${h}_${m}.csv" motions "${common[@]}" --omega 0.6:1.6:0.1
    for bad in 90 -90 95 180; do
      run "refused_${h}_${m}_${bad}.txt" motions --hull "$hull_file" --method "$m" --speed 4 --drift-deg=$bad --omega 0.5 --no-cache
    done
  done
  for d in 0 5 90; do
    mkdir -p "$OUT/contours_${h}_$d"
    run "sections_${h}_$d.csv" sections --hull "$hull_file" --drift-deg $d --contours "$OUT/contours_${h}_$d"
  done
  for c in "$OUT"/contours_"${h}"_0/strip_00[3-5].csv "$OUT"/contours_"${h}"_5/strip_01[5-7].csv; do
    [ -f "$c" ] || continue
    run "section_${h}_$(basename "$(dirname "$c")")_$(basename "$c")" section --contour "$c" --omega 0.2:2.0:0.1
  done
done
echo "wrote $(find "$OUT" -type f | wc -l) files in $OUT"
