#!/usr/bin/env bash
# Whole-render benchmark (docs/PERFORMANCE.md, "Whole renders (issue 5)"). Builds nothing.
#
#   bench/render.sh BUILD_DIR [REPEATS]
#
# BUILD_DIR must hold a Release build of `articula` and, for the stage figures, of
# `bench/bench_render_stages` (configure with -DARTICULA_BUILD_BENCH=ON). Generates the reference
# scene (bench/make_heavy_arm: a 6-link arm, 96 768 triangles per frame) into BUILD_DIR/bench-data,
# writes frames into BUILD_DIR/bench-out (removed afterwards) and prints Markdown tables on stdout.
# REPEATS (default 3): each timed run is repeated and the median reported.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: bench/render.sh BUILD_DIR [REPEATS]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
repeats=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
articula=$build/articula
stages=$build/bench/bench_render_stages
[[ -x $articula ]] || { echo "render.sh: no $articula (build the 'articula' target)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "render.sh: needs GNU time (/usr/bin/time, Debian package 'time')" >&2; exit 2; }
have_stages=1
[[ -x $stages ]] || { have_stages=0; echo "render.sh: no $stages: render-only/encode-only columns skipped (configure with -DARTICULA_BUILD_BENCH=ON)" >&2; }

data=$build/bench-data
out=$build/bench-out
python3 "$here/make_heavy_arm" "$data" >&2
scene=$data/heavy_arm.yaml
long=$data/heavy_arm_long.yaml
frames=120
size=1280x720

now() { date +%s.%N; }
median() { sort -g | awk '{a[NR]=$1} END {if (NR % 2) print a[(NR + 1) / 2]; else printf "%.4f\n", (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
field() { tr ' ' '\n' | sed -n "s/^$1=//p"; }  # a key=value from a bench_render_stages line
load() { cut -d' ' -f1-3 /proc/loadavg; }

# Wall seconds of one `articula render` (the output folder removed before and after).
render_seconds() {
  rm -rf "$out"
  local a b
  a=$(now)
  "$articula" render "$@" --allow-path "$data" -o "$out/frame_####.png" -q
  b=$(now)
  rm -rf "$out"
  echo "$a $b" | awk '{printf "%.4f\n", $2 - $1}'
}

echo "## Machine"
echo
echo "- CPU: $(lscpu | sed -n 's/^Model name:[[:space:]]*//p'), nproc $(nproc)"
rm -rf "$out"
first_line=$("$articula" render "$scene" --allow-path "$data" -o "$out/frame_####.png" --frames 0 --size 64x64 2>&1)
first_line=${first_line%%$'\n'*}
rm -rf "$out"
echo "- articula's first line: \`$first_line\`"
echo "- Mesa (libosmesa6): $(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || echo unknown)"
echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'), load average at start: $(load)"
echo

echo "## Frames/s: $frames frames at $size, shadows on, PNG level 1 (Sub), median of $repeats"
echo
echo "| AA | render only (frames/s) | encode only, 2 threads (frames/s) | encode 1 thread (ms/frame) | end-to-end process (frames/s) | end-to-end after 1st PNG (frames/s) | end-to-end / render only | PNG KiB | load |"
echo "|---|---|---|---|---|---|---|---|---|"
ttf_msaa=""
for aa in none msaa fxaa; do
  # Time to the first PNG for this AA mode (median of 10), for the "after the first PNG" rate.
  ttf=$(for _ in $(seq 10); do render_seconds "$scene" --frames 0 --size "$size" --aa "$aa"; done | median)
  [[ $aa == msaa ]] && ttf_msaa=$ttf
  e2e=$(for _ in $(seq "$repeats"); do render_seconds "$scene" --frames "0-$((frames - 1))" --size "$size" --aa "$aa"; done | median)
  render_fps=- encode_fps=- encode1=- kib=- ratio=-
  if ((have_stages)); then
    lines=$(for _ in $(seq "$repeats"); do "$stages" stages "$scene" "$size" "$aa" "$frames" "$data"; done)
    render_fps=$(echo "$lines" | field render_fps | median)
    encode_fps=$(echo "$lines" | field encode2_fps | median)
    encode1=$(echo "$lines" | field encode1_ms | median)
    kib=$(echo "$lines" | field png_kib | median)
  fi
  e2e_fps=$(awk -v n="$frames" -v s="$e2e" 'BEGIN {printf "%.2f", n / s}')
  steady_fps=$(awk -v n="$frames" -v s="$e2e" -v t="$ttf" 'BEGIN {printf "%.2f", (n - 1) / (s - t)}')
  if ((have_stages)); then
    ratio=$(awk -v e="$e2e_fps" -v s="$steady_fps" -v r="$render_fps" 'BEGIN {printf "%.0f%% (%.0f%% after 1st PNG)", 100 * e / r, 100 * s / r}')
  fi
  echo "| $aa | $render_fps | $encode_fps | $encode1 | $e2e_fps | $steady_fps | $ratio | $kib | $(load) |"
done
echo

echo "## Time to the first PNG (process start to exit, --frames 0, $size, msaa; median of 10)"
echo
echo "| median (s) | load |"
echo "|---|---|"
echo "| $ttf_msaa | $(load) |"
echo

echo "## Peak memory: 10 vs 1000 frames (640x360, msaa, GNU time 'Maximum resident set size')"
echo
echo "| frames | wall (s) | max RSS (MiB) | load |"
echo "|---|---|---|---|"
declare -A rss
for n in 10 1000; do
  rm -rf "$out"
  /usr/bin/time -v -o "$build/bench-time.txt" "$articula" render "$long" --allow-path "$data" -o "$out/frame_####.png" \
    --frames "0-$((n - 1))" --size 640x360 --aa msaa -q
  rm -rf "$out"
  kib=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$build/bench-time.txt")
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$build/bench-time.txt")
  rss[$n]=$kib
  echo "| $n | $wall | $(awk -v k="$kib" 'BEGIN {printf "%.1f", k / 1024}') | $(load) |"
done
rm -f "$build/bench-time.txt"
echo
echo "1000 frames / 10 frames: $(awk -v a="${rss[1000]}" -v b="${rss[10]}" 'BEGIN {printf "%+.1f%%", 100 * (a - b) / b}')"
echo

if ((have_stages)); then
  echo "## PNG level and filter (the clip's middle frame, msaa; one thread, median of 5)"
  echo
  echo "| size | zlib level | filter | encode (ms) | size (KiB) |"
  echo "|---|---|---|---|---|"
  "$stages" png "$scene" 1280x720 "$data"
  "$stages" png "$scene" 1920x1080 "$data"
  echo
fi
echo "Load average at the end: $(load)"
