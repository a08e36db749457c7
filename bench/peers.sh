#!/usr/bin/env bash
# INSTALLS PACKAGES: when they are missing, this script runs
#   apt-get install libmujoco-samples xvfb
# (MuJoCo 2.2.2's sample programs, with `mujoco-record`, and the X virtual framebuffer it needs),
# for this benchmark only: the build and the tests never need them.
#
#   bench/peers.sh BUILD_DIR [PAIRS]
#
# articula against MuJoCo's offscreen renderer on the same arm (docs/PERFORMANCE.md, "Against
# MuJoCo (issue 20)"): bench/make_heavy_arm writes the benchmark arm (96 768 triangles, 6 links,
# 4 s of key-framed motion) as an articula scene and as MJCF, with articula's automatic camera of
# frame 0 (from its sidecar) as MuJoCo's free camera. Then, for 4x multisampling and for none,
# PAIRS (default 3) alternated pairs (A B, then B A) of the whole process at 1280x720, 120 frames:
#   mujoco-record (under Xvfb; it writes raw RGB)  against  articula render -o frame_####.png,
#   and against articula render -o - --stream-format rgb (raw RGB too: like with like),
#   and against articula render --lod 0.5 -o frame_####.png (levels of detail, which are opt-in);
# and the time to the first frame (one frame, whole process). Prints Markdown: frames/s, time to
# the first frame, peak RSS (GNU time), each a median with its range, and the ratio
# articula / MuJoCo taken pair by pair. Builds nothing: configure and build BUILD_DIR first.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: bench/peers.sh BUILD_DIR [PAIRS]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
pairs=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
articula=$build/articula
[[ -x $articula ]] || { echo "peers.sh: no $articula (build the 'articula' target)" >&2; exit 2; }

if ! command -v mujoco-record >/dev/null || ! command -v Xvfb >/dev/null || [[ ! -x /usr/bin/time ]]; then
  if [[ $(id -u) != 0 ]]; then
    echo "peers.sh: needs libmujoco-samples, xvfb and time: sudo apt-get install libmujoco-samples xvfb time" >&2
    exit 2
  fi
  echo "peers.sh: installing libmujoco-samples, xvfb and time (for this benchmark only)" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends libmujoco-samples xvfb time >&2
fi

data=$build/bench-peers
out=$data/out
rm -rf "$data"
mkdir -p "$out"
width=1280 height=720 frames=120
size=${width}x${height}
load() { cut -d' ' -f1-3 /proc/loadavg; }

# articula's automatic camera of frame 0: the eye and the forward axis from the sidecar's
# world_from_camera; MuJoCo's free camera looks at the point of that ray nearest the arm's middle.
python3 "$here/make_heavy_arm" "$data" >&2
"$articula" render "$data/heavy_arm.yaml" --allow-path "$data" --frames 0 --size "$size" --sidecar \
  -o "$out/camera_####.png" -q
camera=$(python3 -c '
import json, sys
m = json.load(open(sys.argv[1]))["camera"]["world_from_camera"]
eye = [m[i][3] for i in range(3)]
forward = [m[i][2] for i in range(3)]
middle = (0.0, 0.0, 0.9)
distance = sum((c - e) * f for c, e, f in zip(middle, eye, forward))
print(*eye, *forward, distance)' "$out/camera_0000.json")
# shellcheck disable=SC2086  # seven numbers
python3 "$here/make_heavy_arm" "$data" --mjcf $camera >&2
rm -f "$out"/camera_*

# MuJoCo's record renders at time 0, one step later, then every 17 steps of 2 ms (its test is
# "more than 1/fps since the last frame"): 4.02 s gives 120 frames, 0.001 s one.
mujoco_duration=4.02

# One Xvfb for every MuJoCo run (record opens an invisible GLFW window); its start is not timed.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$data/display" 2>"$data/xvfb.log" &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
for _ in $(seq 50); do [[ -s $data/display ]] && break; sleep 0.1; done
[[ -s $data/display ]] || { echo "peers.sh: Xvfb did not start (see $data/xvfb.log)" >&2; exit 3; }
export DISPLAY=:$(cat "$data/display")

# Runs one whole process under GNU time; prints "WALL_SECONDS MAX_RSS_KIB FRAMES".
# $1: mujoco-msaa, mujoco-none, png-msaa, png-none, raw-msaa, raw-none, lod-msaa or lod-none; $2: the
# frame count (120 or 1).
run() {
  local kind=$1 n=$2 what=${1%-*} aa=${1#*-}
  rm -rf "$out" && mkdir -p "$out"
  local cmd
  case $what in
    mujoco)
      local duration=$mujoco_duration
      ((n == 1)) && duration=0.001
      cmd=(mujoco-record "$data/heavy_arm_$aa.xml" "$duration" 30 "$out/frames.rgb") ;;
    png) cmd=("$articula" render "$data/heavy_arm.yaml" --allow-path "$data" --frames "0-$((n - 1))"
              --size "$size" --aa "$aa" -q -o "$out/frame_####.png") ;;
    lod) cmd=("$articula" render "$data/heavy_arm.yaml" --allow-path "$data" --frames "0-$((n - 1))"
              --size "$size" --aa "$aa" --lod 0.5 -q -o "$out/frame_####.png") ;;
    raw) cmd=(sh -c '"$@" > "$0"' "$out/frames.rgb" "$articula" render "$data/heavy_arm.yaml" --allow-path "$data"
              --frames "0-$((n - 1))" --size "$size" --aa "$aa" -q -o - --stream-format rgb) ;;
  esac
  # record's main returns 1 when it has written every frame; the frame count is checked below.
  local status=0
  /usr/bin/time -f '%e %M' -o "$data/time.txt" "${cmd[@]}" >/dev/null || status=$?
  if ((status != 0)) && [[ $what != mujoco || $status != 1 ]]; then
    echo "peers.sh: $kind failed (exit $status): ${cmd[*]}" >&2
    exit 3
  fi
  local count
  if [[ $what == png || $what == lod ]]; then
    count=$(find "$out" -name 'frame_*.png' | wc -l)
  else
    count=$(($(stat -c %s "$out/frames.rgb") / (width * height * 3)))
  fi
  rm -rf "$out"
  ((count == n)) || { echo "peers.sh: $kind wrote $count frames, not $n" >&2; exit 3; }
  echo "$(tail -n 1 "$data/time.txt") $count"  # GNU time puts a line before it for a non-zero exit
}

# "MEDIAN (MIN-MAX)" of the numbers on stdin, with printf format $1.
summary() {
  sort -g | awk -v f="$1" '{a[NR] = $1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2
    printf f " (" f "-" f ")", m, a[1], a[NR]}'
}

echo "## Machine"
echo
echo "- CPU: $(lscpu | sed -n 's/^Model name:[[:space:]]*//p'), nproc $(nproc)"
echo "- articula: \`$("$articula" render "$data/heavy_arm.yaml" --allow-path "$data" --frames 0 --size 64x64 -o "$out/x_####.png" 2>&1 | grep -m1 "^articula: $data")\`"
echo "- MuJoCo: libmujoco-samples $(dpkg-query -W -f='${Version}' libmujoco-samples), GLFW under Xvfb $(dpkg-query -W -f='${Version}' xvfb), $(glxinfo -B 2>/dev/null | sed -n 's/^OpenGL renderer string: //p' | head -n 1)"
echo "- Mesa: $(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown)"
echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'), load average at start: $(load)"
echo

declare -A fps ttf rss ratio ttf_ratio
for aa in msaa none; do
  for pair in $(seq "$pairs"); do
    order=(mujoco png raw lod)
    ((pair % 2)) || order=(lod raw png mujoco)
    declare -A wall=()
    for what in "${order[@]}"; do
      result=$(run "$what-$aa" "$frames")
      read -r seconds kib _ <<<"$result"
      wall[$what]=$seconds
      fps[$what-$aa]+="$(awk -v n="$frames" -v s="$seconds" 'BEGIN {printf "%.3f", n / s}') "
      rss[$what-$aa]+="$(awk -v k="$kib" 'BEGIN {printf "%.1f", k / 1024}') "
      result=$(run "$what-$aa" 1)
      read -r first _ <<<"$result"
      ttf[$what-$aa]+="$first "
      wall[first-$what]=$first
    done
    for what in png raw lod; do
      ratio[$what-$aa]+="$(awk -v m="${wall[mujoco]}" -v a="${wall[$what]}" 'BEGIN {printf "%.3f", m / a}') "
      ttf_ratio[$what-$aa]+="$(awk -v m="${wall[first-mujoco]}" -v a="${wall[first-$what]}" 'BEGIN {printf "%.3f", m / a}') "
    done
    echo "$aa pair $pair done, load $(load)" >&2
  done
done

echo "## articula against MuJoCo's record: $frames frames at $size, whole process, $pairs alternated pairs"
echo
echo "Median (range) over the pairs; the ratio is MuJoCo's time / articula's, pair by pair (above 1: articula is faster)."
echo
echo "| AA | program, output | frames/s | ratio to MuJoCo | time to the first frame (s) | its ratio | peak RSS (MiB) |"
echo "|---|---|---|---|---|---|---|"
for aa in msaa none; do
  samples=4x
  [[ $aa == none ]] && samples=none
  for what in mujoco png raw lod; do
    case $what in
      mujoco) label="MuJoCo record, raw RGB" ;;
      png) label="articula, PNG frames" ;;
      raw) label="articula, raw RGB (\`-o -\`)" ;;
      lod) label="articula, PNG frames, \`--lod 0.5\`" ;;
    esac
    r="-" tr="-"
    if [[ $what != mujoco ]]; then
      r="**$(tr ' ' '\n' <<<"${ratio[$what-$aa]}" | grep . | summary '%.2f')x**"
      tr="$(tr ' ' '\n' <<<"${ttf_ratio[$what-$aa]}" | grep . | summary '%.2f')x"
    fi
    echo "| $samples | $label | $(tr ' ' '\n' <<<"${fps[$what-$aa]}" | grep . | summary '%.2f') | $r |" \
      "$(tr ' ' '\n' <<<"${ttf[$what-$aa]}" | grep . | summary '%.2f') | $tr | $(tr ' ' '\n' <<<"${rss[$what-$aa]}" | grep . | summary '%.0f') |"
  done
done
echo
echo "Load average at the end: $(load)"
