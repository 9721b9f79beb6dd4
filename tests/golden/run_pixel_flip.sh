#!/usr/bin/env bash
# Visibility known answer: two scenes that differ in one camera's depth range (Singh's z0, z1)
# must show different surfaces at one pixel. Each surface is told by its mesh's colour: the
# mean of the 3x3 pixels around (X, Y) (8-bit sRGB, read with oiiotool) must lie nearer the
# expected colour than the other one, and within 0.15 of it in every channel.
# Usage: run_pixel_flip.sh POLYVIEW SCENE_BEFORE SCENE_AFTER X Y RGB_BEFORE RGB_AFTER OUT_DIR
#   RGB_* are "r,g,b" in [0, 1] as stored in the PNG (sRGB-encoded), e.g. 0.73,0.67,0.61.
set -euo pipefail
polyview="$1" before="$2" after="$3" x="$4" y="$5" rgb_before="$6" rgb_after="$7" out_dir="$8"
mkdir -p "$out_dir"

# Prints the mean R G B of the 3x3 pixels around (x, y) of image $1.
pixel_mean() {
  oiiotool "$1" --cut "3x3+$((x - 1))+$((y - 1))" --printstats |
    awk '/Stats Avg:/ { print $3, $4, $5; exit }'
}

# Checks that colour "$2" (r g b) is the expected "$3" rather than the other "$4" (both r,g,b).
check() {
  local label="$1" seen="$2" want="$3" other="$4"
  awk -v seen="$seen" -v want="$want" -v other="$other" -v label="$label" 'BEGIN {
    split(seen, s, " "); split(want, w, ","); split(other, o, ",")
    dw = 0; do_ = 0; worst = 0
    for (i = 1; i <= 3; i++) {
      dw += (s[i] - w[i]) ^ 2; do_ += (s[i] - o[i]) ^ 2
      d = s[i] - w[i]; if (d < 0) d = -d; if (d > worst) worst = d
    }
    ok = (dw < do_ && worst <= 0.15)
    printf "pixel_flip: %s: pixel %s, expected %s (off by %.3f at most), other %s: %s\n",
           label, seen, want, worst, other, ok ? "ok" : "WRONG SURFACE"
    exit ok ? 0 : 1
  }'
}

"$polyview" render "$before" -o "$out_dir/before.png" >/dev/null
"$polyview" render "$after" -o "$out_dir/after.png" >/dev/null
status=0
check "before ($(basename "$before"))" "$(pixel_mean "$out_dir/before.png")" "$rgb_before" "$rgb_after" || status=1
check "after ($(basename "$after"))" "$(pixel_mean "$out_dir/after.png")" "$rgb_after" "$rgb_before" || status=1
[ "$status" -eq 0 ] || echo "pixel_flip: the visible surface at ($x, $y) did not change as expected; images in $out_dir"
exit "$status"
