#!/bin/bash
# Renders one articula scene over a Slurm job array: array task K of N renders the K-th of N
# contiguous chunks of the frames (articula render --shard-from-env) into one shared output folder.
#
# Usage (parameters come from the environment, which sbatch passes on by default):
#
#   SCENE=scenes/walker.yaml OUT=/shared/walker/frame_####.png \
#     sbatch --array=0-7 scripts/slurm/render-array.sbatch
#
# or the same with sbatch --export=ALL,SCENE=...,OUT=... (values without commas). On GPU nodes,
# ask for one GPU per task and articula renders on it (docs/distributed.md):
#
#   SCENE=... OUT=... GL=egl-device sbatch --array=0-7 --gres=gpu:1 scripts/slurm/render-array.sbatch
#
#   ARTICULA       the articula executable [articula on PATH]; give an absolute path or one
#                  relative to the submit folder (tasks start there, on a shared file system)
#   SCENE          the scene file (required)
#   OUT            output pattern, e.g. /shared/walker/frame_####.png [articula's default,
#                  out/<scene>/frame_####.png, relative to the submit folder]
#   FRAMES         the frames to split, as for --frames [the whole clip]
#   SIZE           WxH, as for --size [articula's default]
#   ARTICULA_ARGS  more options for `articula render`, split on spaces (e.g. "--aa fxaa
#                  --allow-path /shared/assets")
#   GL             the OpenGL back end, as for --gl [auto: a GPU when the task has one, else
#                  llvmpipe through EGL surfaceless or OSMesa]
#   GL_DEVICE      the GPU, as for --gl-device [the first GPU Slurm bound to the task]. With
#                  --gres=gpu:N Slurm sets CUDA_VISIBLE_DEVICES, and articula counts GPUs in its
#                  order, so 0 is always the task's own first GPU, whatever its number on the node
#   SHARDS         only to rerun some tasks of an earlier array: the N of that array, with task ids
#                  0..N-1 (sbatch --array=2,5 with SHARDS=8 redoes shards 2 and 5 of 8). Unset, N
#                  comes from the array itself, which must then be a dense range like 0-7.
#   MAX_REQUEUES   how many times one task may requeue itself [3]
#
# Submit the array as a dense range of 0-based ids (--array=0-7, or 0-7%2 to run two at a time).
# Rerunning is always safe: --skip-existing leaves finished frames alone and each frame is
# written to a temporary and renamed, so a frame on disk is complete. To finish an interrupted
# render, resubmit the whole array: finished shards take a second.
#
# What the task does with articula's exit code:
#   0        done: the task exits 0.
#   2        bad input (scene, options, frame list): the same on every node, so the task fails
#            with 2 and is not requeued. Fix the input and resubmit.
#   3        environment failure on this node (no GL context, unwritable output, disk full): the
#            task requeues itself with `scontrol requeue` (it may land on another node; frames
#            already written are skipped) up to MAX_REQUEUES times, then fails with 3. Slurm holds
#            a requeued task back for its credential lifetime (AuthInfo cred_expire, 120 s by
#            default) before it can start again.
#   128+sig  stopped by a signal between frames (frames written so far are complete). After the
#            time-limit warning below (SIGUSR1, --signal=B:USR1@120), the task requeues itself
#            like for 3 and the rerun finishes the shard; after scancel or any other signal it
#            ends with that code.
#   other    passed through unchanged (126/127: ARTICULA is not an executable).
# `#SBATCH --requeue` also lets Slurm requeue a task whose node fails or that is preempted.
# A site can requeue on 3 for every job instead with RequeueExit=3 in slurm.conf.
#
# The task log (--output) gets articula's per-frame lines and one summary line per shard:
#   articula: shard 2/8: frames 60-89: 30 written, 0 skipped in 4.2 s -> /shared/walker
#
#SBATCH --job-name=articula
#SBATCH --output=articula-%A_%a.out
#SBATCH --open-mode=append
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --signal=B:USR1@120

set -u

say() { echo "render-array: $*" >&2; }

# Signals, from the start: Slurm's time-limit warning (SIGUSR1, to this shell only) becomes a
# SIGTERM that stops articula between frames, and so do SIGTERM and SIGINT (scancel).
warned=0
child=
# shellcheck disable=SC2317  # called from the traps below
on_signal() { # USR1|TERM|INT
  if [ "$1" = USR1 ]; then
    warned=1
    say "${task:-this task}: time limit near: stopping between frames"
  fi
  if [ -n "$child" ]; then
    kill -TERM "$child" 2>/dev/null
  elif [ "$1" != USR1 ]; then
    exit $((128 + $(kill -l "$1")))
  fi
}
trap 'on_signal USR1' USR1
trap 'on_signal TERM' TERM
trap 'on_signal INT' INT

task="${SLURM_ARRAY_JOB_ID:-?}_${SLURM_ARRAY_TASK_ID:-?} (job ${SLURM_JOB_ID:-?} on ${SLURMD_NODENAME:-$(hostname)})"
restarts=${SLURM_RESTART_COUNT:-0}
max_requeues=${MAX_REQUEUES:-3}

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  say "not a job array task: submit with sbatch --array=0-N (N+1 shards)"
  exit 2
fi
if [ -z "${SCENE:-}" ]; then
  say "$task: set SCENE to the scene file (SCENE=... sbatch ..., or sbatch --export=ALL,SCENE=...)"
  exit 2
fi
articula=${ARTICULA:-articula}
if ! command -v "$articula" >/dev/null 2>&1; then
  say "$task: ARTICULA='$articula' is not an executable here (in $(pwd))"
  exit 2
fi

args=(render "$SCENE" --skip-existing)
if [ -n "${SHARDS:-}" ]; then
  args+=(--shard "$SLURM_ARRAY_TASK_ID/$SHARDS")
else
  # --shard-from-env takes N from the array's min and max ids; a sparse array (1,3 or 0-15:4)
  # would give chunks of the wrong size, so refuse it.
  count=${SLURM_ARRAY_TASK_COUNT:-}
  if [ -n "$count" ] && [ -n "${SLURM_ARRAY_TASK_MIN:-}" ] && [ -n "${SLURM_ARRAY_TASK_MAX:-}" ] &&
    [ "$count" -ne $((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1)) ]; then
    say "$task: the array has $count tasks with ids $SLURM_ARRAY_TASK_MIN-$SLURM_ARRAY_TASK_MAX; submit a dense range" \
      "(--array=0-N), or set SHARDS=N to rerun some tasks of an N-task array"
    exit 2
  fi
  args+=(--shard-from-env)
fi
[ -n "${OUT:-}" ] && args+=(-o "$OUT")
[ -n "${FRAMES:-}" ] && args+=(--frames "$FRAMES")
[ -n "${SIZE:-}" ] && args+=(--size "$SIZE")
[ -n "${GL:-}" ] && args+=(--gl "$GL")
[ -n "${GL_DEVICE:-}" ] && args+=(--gl-device "$GL_DEVICE")
if [ -n "${ARTICULA_ARGS:-}" ]; then
  read -r -a extra <<<"$ARTICULA_ARGS"  # split on spaces, no globbing
  args+=("${extra[@]}")
fi

say "$task, attempt $((restarts + 1)): $articula ${args[*]}"

# articula runs in the background so that this shell can pass signals on (see on_signal).
"$articula" "${args[@]}" &
child=$!
[ "$warned" -eq 1 ] && kill -TERM "$child"
wait "$child"
while kill -0 "$child" 2>/dev/null; do wait "$child"; done  # a trapped signal interrupts wait
wait "$child"
rc=$?
trap - TERM INT
trap "" USR1  # a late warning changes nothing now

requeue() {
  if [ "$restarts" -ge "$max_requeues" ]; then
    say "$task: $1; requeued $restarts times already (MAX_REQUEUES=$max_requeues): failing with $rc"
    return 1
  fi
  say "$task: $1: requeueing (frames written so far are kept and skipped)"
  if scontrol requeue "$SLURM_JOB_ID"; then
    sleep 60  # Slurm ends this task now and starts it again later, possibly on another node
    say "$task: still running a minute after scontrol requeue: failing with $rc"
  else
    say "$task: scontrol requeue failed (submitted with --no-requeue, or JobRequeue=0?): failing with $rc"
  fi
  return 1
}

case $rc in
  0) ;;
  2) say "$task: bad input (exit 2): not requeued; fix the input and resubmit" ;;
  3) requeue "environment failure on ${SLURMD_NODENAME:-this node} (exit 3)" ;;
  *)
    if [ "$rc" -gt 128 ] && [ "$warned" -eq 1 ]; then
      requeue "stopped before the time limit (exit $rc)"
    elif [ "$rc" -gt 128 ]; then
      say "$task: stopped by signal $((rc - 128)) (exit $rc); frames written so far are complete: resubmit to finish"
    else
      say "$task: articula exited with $rc"
    fi
    ;;
esac
exit "$rc"
