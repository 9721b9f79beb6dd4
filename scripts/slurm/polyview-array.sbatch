#!/usr/bin/env bash
#SBATCH --job-name=polyview
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#
# One Slurm array task renders one chunk of a polyview job list:
#
#   TASKS=$(polyview plan SCENE --chunk-size 10 [--frames LIST] [-D ...])
#   CHUNK=10 sbatch --array=0-$((TASKS-1)) scripts/slurm/polyview-array.sbatch SCENE [render args]
#
# runs, in each array task,
#
#   $POLYVIEW render SCENE --chunk-size $CHUNK --task-index auto --skip-existing [-o $OUTPUT] [render args]
#
# and exits with polyview's exit code: 0 done, 1 a retryable failure, 2 bad input (permanent; a
# resubmission fails the same way). Task index t renders job-list items [t*CHUNK, (t+1)*CHUNK);
# --task-index auto reads SLURM_ARRAY_TASK_ID. --skip-existing makes a resubmitted task skip the
# frames whose record and file already match. Give the same --frames / -D arguments and CHUNK
# to `polyview plan`, to this script and to `polyview verify`.
#
# Variables (sbatch passes the submitting shell's environment to the job, --export=ALL):
#   POLYVIEW  the polyview binary (default: polyview on PATH; a path must be valid on the nodes)
#   CHUNK     job-list items per array task (default 10); must match `polyview plan --chunk-size`
#   OUTPUT    output pattern, passed as -o (default: the scene's output.path); relative paths and
#             the scene's output.path are relative to the job's working directory, which is the
#             submission directory unless sbatch --chdir says otherwise
#
# The #SBATCH lines above are defaults; sbatch's command-line options override them (e.g.
# --output=logs/%A_%a.out, --time, --partition, --cpus-per-task).
set -u

POLYVIEW=${POLYVIEW:-polyview}
CHUNK=${CHUNK:-10}

if [ $# -lt 1 ]; then
  echo "usage: [POLYVIEW=...] [CHUNK=K] [OUTPUT=PATTERN] sbatch --array=0-N $0 SCENE [polyview render args]" >&2
  exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "polyview-array: not an array task (submit with sbatch --array=...)" >&2
  exit 2
fi
if ! [[ $CHUNK =~ ^[1-9][0-9]*$ ]]; then
  echo "polyview-array: CHUNK must be a positive integer, got '$CHUNK'" >&2
  exit 2
fi

scene=$1
shift
args=(render "$scene" --chunk-size "$CHUNK" --task-index auto --skip-existing)
if [ -n "${OUTPUT:-}" ]; then
  args+=(-o "$OUTPUT")
fi

echo "polyview-array: ${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID} on $(hostname) in $PWD:" \
  "$POLYVIEW ${args[*]} $*" >&2
"$POLYVIEW" "${args[@]}" "$@"
rc=$?
case $rc in
  0) ;;
  2) echo "polyview-array: task ${SLURM_ARRAY_TASK_ID}: exit 2, bad input (permanent: fix the input before resubmitting)" >&2 ;;
  *) echo "polyview-array: task ${SLURM_ARRAY_TASK_ID}: exit $rc (retryable: resubmit the indices polyview verify reports)" >&2 ;;
esac
exit "$rc"
