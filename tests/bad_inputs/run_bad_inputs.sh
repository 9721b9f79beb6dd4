#!/usr/bin/env bash
# The bad-input suite: every row of cases.txt run through polyview (in an empty folder of its own)
# must exit 2 (or the row's own code: compare exits 4, idiff's code for a file it cannot read)
# within 10 s, with a peak resident memory of at most 1 GiB (POLYVIEW_BAD_INPUT_MAX_RSS_KB; GNU
# time's %M), print exactly one line "FILE: PLACE: what is wrong; what was expected" (beginning
# with the row's FILE: PLACE, saying what was expected or the limit crossed), and leave no file
# behind (in its folder or among the inputs). The largest peak is printed at the end.
# Usage: run_bad_inputs.sh POLYVIEW SOURCE_DIR WORK_DIR
set -uo pipefail
polyview="$1" src="$2" work="$3"
data="${POLYVIEW_DATA:-${XDG_CACHE_HOME:-$HOME/.cache}/polyview-data}"
gen="$work/generated"
"$src/make_bad_inputs.sh" "$polyview" "$src" "$gen" || { echo "make_bad_inputs.sh failed"; exit 1; }
inputs_before=$(find "$src" "$gen" | sort)
max_rss_kb="${POLYVIEW_BAD_INPUT_MAX_RSS_KB:-1048576}"
rss_file="$work/peak_rss"
largest_kb=0 largest_name=""

expand() {
  local s="$1"
  s="${s//\$SRC/$src}" s="${s//\$GEN/$gen}" s="${s//\$DATA/$data}" s="${s//\$OUT/$out}"
  printf '%s' "$s"
}
trim() { sed 's/^ *//; s/ *$//' <<<"$1"; }

failed=0 passed=0 skipped=0
while IFS='|' read -r name args file place expected; do
  name=$(trim "$name")
  [[ -z "$name" || "$name" == \#* ]] && continue
  out="$work/out/$name"
  rm -rf "$out" && mkdir -p "$out"
  args=$(expand "$(trim "$args")") file=$(expand "$(trim "$file")") place=$(expand "$(trim "$place")")
  expected=$(trim "${expected:-2}")
  if [[ "$args" == *"$data"* && ! -d "$data/assimp" ]]; then
    # Under CI (or POLYVIEW_REQUIRE_DATA=1, as scripts/test.sh sets) missing data is a failure.
    if [ "${CI:-}" = true ] || [ "${POLYVIEW_REQUIRE_DATA:-}" = 1 ]; then
      echo "FAIL $name: needs the test data ($data; scripts/fetch-data.sh), required here"
      failed=$((failed + 1))
    else
      echo "SKIP $name: needs the test data ($data; scripts/fetch-data.sh)"
      skipped=$((skipped + 1))
    fi
    continue
  fi
  # shellcheck disable=SC2086  # the arguments are words (no paths with spaces)
  # time(1) waits for timeout(1), which waits for polyview: %M is polyview's peak (its last line).
  output=$(cd "$out" && /usr/bin/time -f %M -o "$rss_file" timeout 10 "$polyview" $args 2>&1 < /dev/null)
  code=$?
  rss_kb=$(tail -n 1 "$rss_file")
  problems=()
  [[ "$rss_kb" =~ ^[0-9]+$ ]] || { problems+=("no peak memory measured"); rss_kb=0; }
  [ "$rss_kb" -gt "$max_rss_kb" ] && problems+=("peak memory $rss_kb KiB, more than $max_rss_kb KiB")
  [ "$rss_kb" -gt "$largest_kb" ] && largest_kb=$rss_kb largest_name=$name
  [ "$code" -eq 124 ] && problems+=("did not finish within 10 s")
  [ "$code" -ne "$expected" ] && [ "$code" -ne 124 ] && problems+=("exit code $code, expected $expected")
  [[ "$output" == "$file: $place"* ]] || problems+=("message does not begin with \"$file: $place\"")
  [[ -n "$output" && "$output" != *$'\n'* ]] || problems+=("output is not exactly one line")
  # A limit's message names the limit crossed; a typo's suggestion ("did you mean") is what was expected.
  if [[ "$output" != *"expected"* && "$output" != *"more than the limit"* && "$output" != *"did you mean"* ]]; then
    problems+=("message does not say what was expected")
  fi
  leftover=$(find "$out" -mindepth 1)
  [ -n "$leftover" ] && problems+=("left files: $leftover")
  if [ ${#problems[@]} -eq 0 ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    printf 'FAIL %s: %s\n  polyview %s\n  output: %s\n' "$name" "$(IFS=';'; echo "${problems[*]}")" "$args" "$output"
  fi
done < "$src/cases.txt"

if [ "$(find "$src" "$gen" | sort)" != "$inputs_before" ]; then
  echo "FAIL: files appeared among the inputs:"
  diff <(echo "$inputs_before") <(find "$src" "$gen" | sort)
  failed=$((failed + 1))
fi
echo "bad inputs: $passed passed, $failed failed, $skipped skipped; largest peak memory $largest_kb KiB ($largest_name)"
[ "$failed" -eq 0 ]
