#!/usr/bin/env bash
# Output safety, one PART per ctest test:
#   escape     names from -o patterns and sweep values never leave the output folder
#   atomic     a frame rendered over an existing file leaves the old bytes or the new, never a mix
#   read_only  a read-only folder: exit 1 or 2, a message naming the file, nothing left there
#   full_disk  a full disk (a 64 KiB tmpfs): the same, and an existing file keeps its bytes
#   symlink    a scene's own output path cannot leave the working directory through a link in it
#   planted_temporary  a link planted under a frame's or record's temporary name is not followed
#   read_only_cache    object movies in a read-only folder: om prepare, morph and render cache their
#              triangles per user ($XDG_CACHE_HOME/polyview) or in --cache DIR, and use a cache
#              already in the folder as it is
# read_only, full_disk and read_only_cache mount a tmpfs as root; they exit 77 (skipped) where
# mount is refused.
# Usage: run_output_safety.sh POLYVIEW SCENE WORK_DIR PART
set -uo pipefail
polyview="$1" scene="$2" work="$3" part="$4"
src_dir=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($part): $*"; exit 1; }

# Expects polyview ARGS... to fail (exit 1 or 2) naming FILE, leaving FOLDER holding only KEEP.
expect_clean_failure() {
  local file="$1" folder="$2" keep="$3"; shift 3
  local output code
  output=$(timeout 60 "$polyview" "$@" 2>&1); code=$?
  [ "$code" -eq 1 ] || [ "$code" -eq 2 ] || fail "exit code $code, expected 1 or 2: $output"
  [[ "$output" == *"$file"* ]] || fail "the message does not name $file: $output"
  local left; left=$(cd "$folder" && find . -mindepth 1 | grep -vx "$keep" || true)
  [ -z "$left" ] || fail "left in $folder: $left"
  echo "ok: $output"
}

# A tmpfs at DIR with OPTIONS, unmounted on exit; exits 77 where mounting is not permitted.
mount_tmpfs() {
  mkdir -p "$1"
  if [ "$(id -u)" -ne 0 ] || ! mount -t tmpfs -o "$2" tmpfs "$1" 2> /dev/null; then
    echo "SKIP ($part): needs root and permission to mount a tmpfs"
    exit 77
  fi
  trap 'umount "'"$1"'"' EXIT
}

big=(-D /output/width=512 -D /output/height=384)
case "$part" in
  escape)
    mkdir -p "$work/out"
    expect_clean_failure "outside the output folder" "$work" ./out \
      render "$scene" -o "$work/out/{sweep}/../../../x.png" --sweep /output/width=64,65
    # Sweep values name files with [A-Za-z0-9._-] only (docs/BATCH.md): "../../x.png" and an
    # absolute value are names inside the folder, not paths.
    "$polyview" render "$scene" -o "$work/out/{path}.png" --sweep "/output/path=../../x.png,$work/x.png" > /dev/null ||
      fail "sweep values with '/' were refused"
    [ -f "$work/out/_.._.._x.png.png" ] || fail "the sweep value ../../x.png did not land inside $work/out"
    [ "$(find "$work/out" -mindepth 1 -name '*.png' -printf '%P\n' | grep -c '^[A-Za-z0-9._-]*$')" -eq 2 ] ||
      fail "the absolute sweep value did not land directly inside $work/out: $(find "$work/out" -mindepth 1)"
    [ -z "$(find "$work/.." -maxdepth 2 -name 'x.png*')" ] || fail "x.png was written outside $work/out"
    ;;
  atomic)
    # A reader copies the file while frames are written over it: each copy is the old bytes or
    # one whole new image (any of the frames: each is rendered at another size).
    target="$work/f.png"
    printf 'OLD CONTENT' > "$target"
    inode=$(stat -c %i "$target")
    "$polyview" render "$scene" "${big[@]}" -o "$target" > /dev/null &
    writer=$!
    n=0
    while kill -0 "$writer" 2> /dev/null; do
      cp "$target" "$work/copy_$n" 2> /dev/null && n=$((n + 1))
    done
    wait "$writer" || fail "the render failed"
    for copy in "$work"/copy_*; do
      cmp -s "$copy" "$target" || [ "$(cat "$copy")" = "OLD CONTENT" ] || fail "$copy is neither the old file nor the new"
    done
    [ "$(stat -c %i "$target")" != "$inode" ] || fail "the file was rewritten in place, not replaced"
    [ -z "$(find "$work" -name '.*tmp*')" ] || fail "a temporary file was left"
    echo "ok: $n copies taken during the write, each the old or the new file"
    ;;
  read_only)
    mount_tmpfs "$work/ro" size=1m
    printf 'OLD CONTENT' > "$work/ro/f.png"
    mount -o remount,ro "$work/ro" || fail "cannot remount read-only"
    expect_clean_failure "$work/ro/g.png" "$work/ro" ./f.png render "$scene" -o "$work/ro/g.png"
    expect_clean_failure "$work/ro/f.png" "$work/ro" ./f.png render "$scene" -o "$work/ro/f.png"
    expect_clean_failure "$work/ro/sub/f.png" "$work/ro" ./f.png render "$scene" -o "$work/ro/sub/f.png"
    [ "$(cat "$work/ro/f.png")" = "OLD CONTENT" ] || fail "the existing file was changed"
    ;;
  full_disk)
    mount_tmpfs "$work/full" size=64k
    printf 'OLD CONTENT' > "$work/full/f.png"
    # 8 KiB left: room for a record (334 bytes) but not a 512x384 frame (15 KiB PNG, 44 KiB EXR);
    # then none at all.
    head -c $((64 * 1024 - 4096 - 8192)) /dev/zero > "$work/full/fill"
    for left in 8k 0; do
      [ "$left" = 0 ] && cat /dev/zero >> "$work/full/fill" 2> /dev/null
      for format in png exr; do
        expect_clean_failure "$work/full/f.$format" "$work/full" './f.png\|./fill' \
          render "$scene" "${big[@]}" -o "$work/full/f.$format"
      done
    done
    [ "$(cat "$work/full/f.png")" = "OLD CONTENT" ] || fail "the existing file was changed"
    ;;
  symlink)
    # The check used to read the path's text only: "out/f.png" with out -> elsewhere passed.
    mkdir -p "$work/inside/real" "$work/outside"
    ln -s "$work/outside" "$work/inside/out"
    ln -s "$work/outside" "$work/inside/real/deeper"
    cd "$work/inside" || fail "cd"
    expect_clean_failure "leaves the working directory through a symbolic link" "$work/outside" "" \
      render "$scene" -D /output/path=out/f.png
    expect_clean_failure "leaves the working directory through a symbolic link" "$work/outside" "" \
      render "$scene" -D /output/path=real/deeper/new/f_####.png
    # A folder that is really inside, and one that does not exist yet, are fine.
    "$polyview" render "$scene" -D /output/path=real/f.png > /dev/null || fail "an output inside was refused"
    "$polyview" render "$scene" -D /output/path=new/sub/f.png > /dev/null || fail "a new folder was refused"
    [ -f real/f.png ] && [ -f new/sub/f.png ] || fail "the outputs inside were not written"
    echo "ok: links out of the working directory refused, folders inside written"
    ;;
  planted_temporary)
    # The writer's temporaries are ".NAME.tmpPID": a link planted under that name made polyview
    # write through it. The PID is known before the run: the subshell that execs polyview keeps it.
    mkdir -p "$work/out"
    printf 'precious' > "$work/victim"
    (sleep 1; exec "$polyview" render "$scene" -o "$work/out/f.png") > "$work/log" 2>&1 &
    pid=$!
    ln -s "$work/victim" "$work/out/.f.png.tmp$pid"
    ln -s "$work/victim" "$work/out/.f.png.record.json.tmp$pid"
    wait "$pid" || fail "the render failed: $(cat "$work/log")"
    [ "$(cat "$work/victim")" = precious ] || fail "the planted link's target was overwritten"
    [ -f "$work/out/f.png" ] && [ ! -L "$work/out/f.png" ] || fail "f.png is not a new regular file"
    [ -f "$work/out/f.png.record.json" ] && [ ! -L "$work/out/f.png.record.json" ] || fail "the record is not a new file"
    [ -L "$work/out/.f.png.tmp$pid" ] || fail "the planted link was removed or replaced"
    echo "ok: planted links left alone, the frame and its record written as new files"
    ;;
  read_only_cache)
    mount_tmpfs "$work/ro" size=16m
    "$polyview" om capture knotted_mug --pan 0:330:30 --tilt 0:60:30 --size 64x48 -o "$work/ro/om" > /dev/null 2>&1 ||
      fail "om capture failed"
    "$polyview" render "$scene" -D /output/width=128 -D /output/height=64 -o "$work/pano.png" > /dev/null ||
      fail "the panorama was not rendered"
    mount -o remount,ro "$work/ro" || fail "cannot remount read-only"
    listing=$(cd "$work/ro" && find . -printf '%p %s\n' | sort)
    unchanged() { [ "$(cd "$work/ro" && find . -printf '%p %s\n' | sort)" = "$listing" ] || fail "$1 changed the read-only folder"; }
    export XDG_CACHE_HOME="$work/xdg"
    out=$("$polyview" om prepare "$work/ro/om" 2>&1) || fail "om prepare of a read-only object movie: $out"
    [[ "$out" == *"; cache $work/xdg/polyview/om-"* ]] || fail "om prepare did not use the per-user cache: $out"
    ls "$work"/xdg/polyview/om-*/triangle_0000.exr > /dev/null || fail "no entry in the per-user cache"
    out=$("$polyview" om prepare "$work/ro/om" 2>&1) || fail "second om prepare: $out"
    [[ "$out" == *" 0 computed (0 repaired)"* ]] || fail "the per-user cache was not reused: $out"
    out=$("$polyview" morph "$work/ro/om" --pan 17 --tilt 12 -o "$work/view.png" 2>&1) || fail "morph: $out"
    [[ "$out" != *"not prepared"* ]] || fail "morph did not find the per-user cache: $out"
    out=$(PV_TEST_PANO="$work/pano.png" PV_TEST_OM="$work/ro/om" "$polyview" render "$src_dir/augmented_read_only.json" \
      -o "$work/augmented.png" --cache "$work/cache" 2>&1) || fail "render of an augmented scene: $out"
    ls "$work"/cache/om-*/triangle_*.exr > /dev/null || fail "render --cache wrote no entry in $work/cache"
    out=$("$polyview" morph "$work/ro/om" --pan 40 --tilt 20 -o "$work/view2.png" --cache "$work/cache2" 2>&1) ||
      fail "morph --cache: $out"
    ls "$work"/cache2/om-*/triangle_*.exr > /dev/null || fail "morph --cache wrote no entry in $work/cache2"
    unchanged "om prepare, morph and render"
    # A cache prepared in the folder before it became read-only is used as it is.
    mount -o remount,rw "$work/ro" && "$polyview" om prepare "$work/ro/om" > /dev/null 2>&1 &&
      mount -o remount,ro "$work/ro" || fail "preparing in the folder failed"
    listing=$(cd "$work/ro" && find . -printf '%p %s\n' | sort)
    export XDG_CACHE_HOME="$work/xdg2"
    out=$("$polyview" om prepare "$work/ro/om" 2>&1) || fail "om prepare with a shipped cache: $out"
    [[ "$out" == *" 0 computed (0 repaired)"* ]] || fail "the shipped cache was not used: $out"
    out=$("$polyview" morph "$work/ro/om" --pan 17 --tilt 12 -o "$work/view3.png" 2>&1) || fail "morph: $out"
    [ ! -e "$work/xdg2" ] || fail "something was computed although the folder holds a cache: $(find "$work/xdg2")"
    unchanged "using the shipped cache"
    echo "ok: read-only object movies cached per user and in --cache, a shipped cache used as is"
    ;;
  *) fail "unknown part" ;;
esac
