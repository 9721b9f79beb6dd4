#!/usr/bin/env bash
# The bad-input suite: every row of cases.txt run through polyview (in an empty folder of its own)
# must exit 2 within 10 s, print exactly one line "FILE: PLACE: what is wrong; what was expected"
# (beginning with the row's FILE: PLACE, saying what was expected or the limit crossed), and leave
# no file behind (in its folder or among the inputs).
# Usage: run_bad_inputs.sh POLYVIEW SOURCE_DIR WORK_DIR
set -uo pipefail
polyview="$1" src="$2" work="$3"
data="${POLYVIEW_DATA:-$HOME/.cache/polyview-data}"
gen="$work/generated"
"$src/make_bad_inputs.sh" "$polyview" "$src" "$gen" || { echo "make_bad_inputs.sh failed"; exit 1; }
inputs_before=$(find "$src" "$gen" | sort)

expand() {
  local s="$1"
  s="${s//\$SRC/$src}" s="${s//\$GEN/$gen}" s="${s//\$DATA/$data}" s="${s//\$OUT/$out}"
  printf '%s' "$s"
}
trim() { sed 's/^ *//; s/ *$//' <<<"$1"; }

# Cases whose message does not yet say what was expected: the glTF, GLB, gzip and binary STL
# readers' (lib/mesh/load_gltf.cpp, gltf_accessors.cpp, binary_mesh_sizes.cpp, mesh_file_bytes.cpp).
# Remove a name once its message does; a new case is never added here.
no_expected_yet=" ply_gzip_truncated stl_binary_truncated gltf_count_past_buffer glb_truncated "
no_expected_yet+=" gltf_index_range_sample gltf_vertex_arrays_sample "

failed=0 passed=0 skipped=0
while IFS='|' read -r name args file place; do
  name=$(trim "$name")
  [[ -z "$name" || "$name" == \#* ]] && continue
  out="$work/out/$name"
  rm -rf "$out" && mkdir -p "$out"
  args=$(expand "$(trim "$args")") file=$(expand "$(trim "$file")") place=$(expand "$(trim "$place")")
  if [[ "$args" == *"$data"* && ! -d "$data/assimp" ]]; then
    echo "SKIP $name: needs the test data ($data; scripts/fetch-data.sh)"
    skipped=$((skipped + 1))
    continue
  fi
  # shellcheck disable=SC2086  # the arguments are words (no paths with spaces)
  output=$(cd "$out" && timeout 10 "$polyview" $args 2>&1 < /dev/null)
  code=$?
  problems=()
  [ "$code" -eq 124 ] && problems+=("did not finish within 10 s")
  [ "$code" -ne 2 ] && [ "$code" -ne 124 ] && problems+=("exit code $code, expected 2")
  [[ "$output" == "$file: $place"* ]] || problems+=("message does not begin with \"$file: $place\"")
  [[ -n "$output" && "$output" != *$'\n'* ]] || problems+=("output is not exactly one line")
  if [[ "$output" != *"expected"* && "$output" != *"more than the limit"* && "$no_expected_yet" != *" $name "* ]]; then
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
echo "bad inputs: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
