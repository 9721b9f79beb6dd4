#!/usr/bin/env bash
# `polyview check`'s HTML report, as a browser shows it: a small golden folder is made from three
# cases of tests/golden (the helix's reference flipped so it fails; its folder name has a space
# and an '&' to exercise escaping), checked with --report, the report's folder moved elsewhere (it
# must hold everything it references), then loaded in headless Chromium. The dumped DOM must show
# the failure first and every image loaded (the page's script marks each <img> by naturalWidth).
# Exit 77 (skipped) when chromium is not installed; a failure under CI (tests/skip_or_fail.sh).
# Usage: run_check_report.sh POLYVIEW GOLDEN_SRC_DIR OUT_DIR
set -euo pipefail
polyview="$1" src="$2" out="$3"
chromium="${CHROMIUM:-chromium}"
# shellcheck source=../skip_or_fail.sh
. "$(dirname "$0")/../skip_or_fail.sh"
command -v "$chromium" >/dev/null || skip_or_fail "$chromium is not installed (scripts/setup.sh installs it)"
fail() { echo "check_report: $*"; exit 1; }

rm -rf "$out" && mkdir -p "$out/golden"
altered="helix altered & co"
cp -r "$src/bunny" "$src/knotted_mug_exr" "$out/golden/"
cp -r "$src/helix" "$out/golden/$altered"
oiiotool "$src/helix/reference.png" --flip -o "$out/golden/$altered/reference.png"

status=0
"$polyview" check "$out/golden" --report "$out/run/report.html" > "$out/check.txt" || status=$?
cat "$out/check.txt"
[ "$status" -eq 1 ] || fail "expected exit 1 (a case fails), got $status"
grep -q "^FAIL $altered: " "$out/check.txt" || fail "no FAIL line for '$altered'"
[ "$(grep -c '^PASS ' "$out/check.txt")" -eq 2 ] || fail "expected two PASS lines"

# The artifact is the report and its images folder: move them and load from the new place.
mv "$out/run" "$out/artifact"
"$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking \
  --user-data-dir="$out/chromium-profile" --virtual-time-budget=10000 \
  --dump-dom "file://$out/artifact/report.html" > "$out/dom.html" 2> "$out/chromium.log" ||
  fail "chromium failed; see $out/chromium.log"
dom="$out/dom.html"
grep -q '<h1>polyview check' "$dom" || fail "the page did not load; see $dom"
# Three cases, five <img> each (reference and new twice for the hover swap, one diff).
grep -q 'data-images-loaded="15"' "$dom" || fail "not all 15 images loaded: $(grep -o 'data-images-[a-z]*="[0-9]*"' "$dom" | tr '\n' ' ')"
grep -q 'data-images-broken="0"' "$dom" || fail "some images are broken; see $dom"
first=$(grep -o '<section [^>]*>' "$dom" | head -1)
[[ "$first" == *'data-verdict="fail"'* && "$first" == *'data-name="helix altered &amp; co"'* ]] ||
  fail "the first case is not the failure: $first"
# The failing case's own images: all loaded, at the render's width (320 pixels).
section=$(awk '/<section /{n++} n==1' "$dom" | sed '/<\/section>/q')
[ "$(grep -o 'data-state="loaded" data-width="320"' <<< "$section" | wc -l)" -eq 5 ] ||
  fail "the failing case's images did not all display at 320 pixels wide"
order=$(grep -o 'data-verdict="[a-z]*"' "$dom" | tr '\n' ' ')
[ "$order" = 'data-verdict="fail" data-verdict="pass" data-verdict="pass" ' ] || fail "wrong order: $order"
echo "check_report: the report loads in $("$chromium" --version 2>/dev/null | head -1), failure first, 15 images displayed"
