#!/usr/bin/env bash
# A 100-frame scene rendered as a Slurm array job on a real single-node cluster started here
# (scripts/slurm/local-cluster.sh), with a failure injected: one array task exits 1 and one
# written frame of another task is damaged afterwards. `polyview verify --chunk-size` must report
# exactly those two task indices; resubmitting only them (sbatch --array=LIST) must complete the
# set, and every frame must be byte-identical to a local single-process render.
#
#   tests/slurm/test_slurm_array.sh POLYVIEW [WORKDIR]
#
# WORKDIR (default: a new temporary folder) receives the cluster, the scene, the frames and the
# job logs; it is removed on success unless KEEP=1, kept on failure. Exit 77 (skipped) when
# this is not root, or when Slurm is not installed (a failure under CI: tests/skip_or_fail.sh).
# The cluster is always stopped on exit.
set -euo pipefail

[ $# -ge 1 ] || { echo "usage: $0 POLYVIEW [WORKDIR]" >&2; exit 2; }
polyview=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
cluster_sh=$repo/scripts/slurm/local-cluster.sh
array_sbatch=$repo/scripts/slurm/polyview-array.sbatch

# shellcheck source=../skip_or_fail.sh
. "$here/../skip_or_fail.sh"
for tool in slurmctld slurmd sbatch squeue scontrol sinfo munged; do
  command -v "$tool" >/dev/null ||
    skip_or_fail "$tool is not installed (apt-get install slurmctld slurmd slurm-client munge)"
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the local Slurm cluster needs root (slurmd starts jobs as their users)"
  exit 77
fi

own_work=1
if [ $# -ge 2 ]; then
  work=$2
  own_work=0
  # A run killed from outside (ctest's timeout kills without a trap) may have left its cluster.
  [ -f "$work/cluster/etc/slurm.conf" ] && "$cluster_sh" stop "$work/cluster" >/dev/null 2>&1
  rm -rf "$work"
  mkdir -p "$work"
else
  work=$(mktemp -d /tmp/polyview-slurm-test.XXXXXX)
fi
work=$(cd "$work" && pwd)
chmod 0755 "$work"  # munged (run as the munge user) must reach its socket under it
ok=0
cleanup() {
  "$cluster_sh" stop "$work/cluster" >/dev/null 2>&1 || true
  if [ $ok -eq 1 ] && [ "${KEEP:-0}" != 1 ] && [ $own_work -eq 1 ]; then
    rm -rf "$work"
  elif [ $ok -eq 0 ]; then
    echo "test_slurm_array: kept $work" >&2
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

t_start=$SECONDS
step() { echo "[$((SECONDS - t_start))s] $*"; }
fail() {
  echo "FAIL: $*" >&2
  for f in "$work"/logs/*.out; do
    [ -f "$f" ] && { echo "----- $f" >&2; cat "$f" >&2; }
  done
  for f in "$work"/cluster/log/*.log; do
    [ -f "$f" ] && { echo "----- $f (last 30 lines)" >&2; tail -n 30 "$f" >&2; }
  done
  exit 1
}

chunk=10
fail_task=3      # this array task exits 1 in the first submission (the wrapper below)
damage_frame=57  # this frame (task 5) is damaged after the first submission
damage_task=$((damage_frame / chunk))
expected_resubmit="$fail_task,$damage_task"

# A 100-frame sequence: the camera orbits half-way round a small procedural mesh over frames
# 0-99 (the animation range, so no --frames anywhere), 64x48, no MSAA.
cd "$work"
mkdir -p logs
cat >scene.json <<'EOF'
{
  "output": {"width": 64, "height": 48, "samples": 1, "background": [0.1, 0.1, 0.12, 1.0],
             "path": "out/frame_####.png"},
  "camera": {"eye": [2.2, 1.6, 2.8], "center": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40,
             "near": 0.1, "far": 20},
  "meshes": [{"procedural": "knotted_mug", "color": [0.8, 0.45, 0.2]}],
  "lights": [{"type": "directional", "direction": [0.4, 1.0, 0.6], "intensity": 1.0},
             {"type": "headlight", "intensity": 0.3}],
  "animation": {"start": 0, "end": 99, "orbits": [{"camera": "/camera", "degrees": 180}]}
}
EOF
out_pattern='farm/frame_####.png'  # the array tasks' -o (OUTPUT), also given to verify

# The polyview the array tasks run: the real one, except that the task named by FAIL_TASK (set
# only for the first submission) fails as a retryable error would, before writing anything.
cat >polyview-wrapper.sh <<EOF
#!/bin/sh
if [ -n "\${FAIL_TASK:-}" ] && [ "\${SLURM_ARRAY_TASK_ID:-}" = "\$FAIL_TASK" ]; then
  echo "injected failure in array task \$SLURM_ARRAY_TASK_ID" >&2
  exit 1
fi
exec "$polyview" "\$@"
EOF
chmod +x polyview-wrapper.sh

step "starting the cluster"
"$cluster_sh" start "$work/cluster" || fail "the local cluster did not start"
export SLURM_CONF=$work/cluster/etc/slurm.conf

tasks=$("$polyview" plan scene.json --chunk-size "$chunk") || fail "polyview plan failed"
[ "$tasks" = 10 ] || fail "polyview plan printed '$tasks', expected 10 (100 frames, chunks of $chunk)"
step "polyview plan: $tasks tasks"

# Waits until the job has left squeue, then checks each array task's final state:
# wait_job JOB "IDX:STATE:EXIT ..." (the tasks that must be listed).
wait_job() {
  local job=$1 expect=$2 t0=$SECONDS
  while [ -n "$(squeue -h -j "$job" -o %i 2>/dev/null)" ]; do
    [ $((SECONDS - t0)) -lt 240 ] || fail "job $job still in squeue after 240 s: $(squeue -j "$job")"
    sleep 0.2
  done
  local got
  got=$(scontrol -o show job "$job" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .* ExitCode=\([0-9]*\):.*/\1:\2:\3/p' | sort -n | tr '\n' ' ')
  got=${got% }
  [ "$got" = "$expect" ] || fail "job $job: task states '$got', expected '$expect'"
  step "job $job done after $((SECONDS - t0))s: $got"
}

step "submitting the array (task $fail_task will fail)"
job=$(POLYVIEW=$work/polyview-wrapper.sh CHUNK=$chunk OUTPUT=$out_pattern FAIL_TASK=$fail_task \
  sbatch --parsable --array=0-$((tasks - 1)) --output="$work/logs/%A_%a.out" \
  "$array_sbatch" scene.json) || fail "sbatch failed"
job=${job%%;*}
expect=""
for i in $(seq 0 $((tasks - 1))); do
  if [ "$i" = "$fail_task" ]; then expect+="$i:FAILED:1 "; else expect+="$i:COMPLETED:0 "; fi
done
wait_job "$job" "${expect% }"

n=$(find farm -name 'frame_*.png' | wc -l)
[ "$n" = 90 ] || fail "after the first submission $n frames exist, expected 90 (task $fail_task failed)"

# Damage one frame of another task (the record still names the original sha256).
damaged=$(printf 'farm/frame_%04d.png' "$damage_frame")
[ -f "$damaged" ] || fail "$damaged was not written"
[ -f "$damaged.record.json" ] || fail "$damaged.record.json was not written"
printf 'x' | dd of="$damaged" bs=1 seek=100 conv=notrunc status=none
# A frame of the same task that must be skipped, not rewritten, by the resubmission.
kept=$(printf 'farm/frame_%04d.png' $((damage_task * chunk)))
kept_inode=$(stat -c %i "$kept")

step "polyview verify"
set +e
"$polyview" verify scene.json -o "$out_pattern" --chunk-size "$chunk" >verify1.txt 2>verify1.err
rc=$?
set -e
cat verify1.txt
[ $rc -eq 1 ] || fail "verify exited $rc with frames missing and damaged, expected 1 ($(cat verify1.err))"
last=$(tail -n 1 verify1.txt)
[ "$last" = "resubmit: $expected_resubmit" ] || fail "verify's last line is '$last', expected 'resubmit: $expected_resubmit'"
# One line per missing or damaged frame: the failed task's 10 and the damaged one.
problems=$(($(wc -l <verify1.txt) - 1))
[ "$problems" = $((chunk + 1)) ] || fail "verify listed $problems frames, expected $((chunk + 1))"
grep -q "frame_$(printf %04d "$damage_frame")" verify1.txt || fail "verify did not name $damaged"

resubmit=${last#resubmit: }
step "resubmitting only --array=$resubmit"
job2=$(POLYVIEW=$work/polyview-wrapper.sh CHUNK=$chunk OUTPUT=$out_pattern \
  sbatch --parsable --array="$resubmit" --output="$work/logs/%A_%a.out" \
  "$array_sbatch" scene.json) || fail "sbatch (resubmission) failed"
job2=${job2%%;*}
expect=""
for i in ${resubmit//,/ }; do expect+="$i:COMPLETED:0 "; done
wait_job "$job2" "${expect% }"

[ "$(stat -c %i "$kept")" = "$kept_inode" ] || fail "$kept was rewritten by the resubmission (--skip-existing should skip it)"

step "polyview verify again"
"$polyview" verify scene.json -o "$out_pattern" --chunk-size "$chunk" >verify2.txt 2>&1 \
  || fail "verify after the resubmission exited $?: $(cat verify2.txt)"

step "local single-process render"
"$polyview" render scene.json -o local/frame_####.png >local.txt 2>&1 \
  || fail "local render failed: $(cat local.txt)"

n_farm=$(find farm -name 'frame_*.png' | wc -l)
n_local=$(find local -name 'frame_*.png' | wc -l)
[ "$n_farm" = 100 ] && [ "$n_local" = 100 ] || fail "frames: $n_farm from the cluster, $n_local local, expected 100 each"
for f in local/frame_*.png; do
  cmp -s "$f" "farm/${f#local/}" || fail "farm/${f#local/} differs from the local render $f"
done

cmp -s farm/frame_0000.png farm/frame_0050.png && fail "frames 0 and 50 are identical: the scene is not animated"

ok=1
step "PASS: 100 frames over $tasks array tasks, tasks $expected_resubmit resubmitted, byte-identical to the local render"
