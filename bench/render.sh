#!/usr/bin/env bash
# Whole-render benchmark (docs/PERFORMANCE.md, "Whole renders (issue 5)"). Builds nothing.
#
#   bench/render.sh BUILD_DIR [REPEATS] [BACKEND]
#   bench/render.sh BUILD_DIR --compare-backends [PAIRS]
#   bench/render.sh BUILD_DIR --passes [PAIRS]
#   bench/render.sh BUILD_DIR --video [PAIRS]
#
# BUILD_DIR must hold a Release build of `articula` and, for the stage figures, of
# `bench/bench_render_stages` (configure with -DARTICULA_BUILD_BENCH=ON). Generates the reference
# scene (bench/make_heavy_arm: a 6-link arm, 96 768 triangles per frame) into BUILD_DIR/bench-data,
# writes frames into BUILD_DIR/bench-out (removed afterwards) and prints Markdown tables on stdout.
# REPEATS (default 3): each timed run is repeated and the median reported. BACKEND: the GL back
# end, as for articula's --gl [ARTICULA_GL, else auto]; the Machine section names the one taken
# and its GL_RENDERER. When gl-info finds a hardware EGL device, a GPU section follows (1080p and
# 4K, 4x MSAA, about 100k and 1M triangles), so the figure can be taken on a GPU machine.
#
# --compare-backends: only egl-surfaceless against osmesa, alternated in one run (A B A B, PAIRS
# pairs, default 3): the whole process's frames/s (120 frames, 1280x720, msaa) and the time to
# the first PNG (median of 5 per pair), each back end's median and range over the pairs.
#
# --passes: only the cost of the depth and ids passes (docs/PERFORMANCE.md, "Passes (issue 15)"):
# 1280x720, msaa, colour alone against --pass color,depth,ids, PAIRS alternated pairs (default 5)
# of render only and end to end (bench_render_stages passes, 120 frames) and of the whole
# `articula render` process, then the 16-bit PNG encode times of one frame's depth and ids.
#
# --video: only the cost of encoding a video behind the renderer (docs/PERFORMANCE.md, "Video
# (issue 15)"): 1280x720, msaa, 120 frames, PAIRS alternated pairs (default 5) of render only and
# to .mp4 (bench_render_stages video), the same for .webm and .apng (and .gif at 640x360: ffmpeg
# holds a GIF's whole clip in memory), then the whole `articula render` process to PNG frames and
# to clip.mp4, alternated.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: bench/render.sh BUILD_DIR [REPEATS] [BACKEND] | BUILD_DIR --compare-backends [PAIRS]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
compare=0
passes=0
video=0
if [[ ${2:-} == --compare-backends ]]; then
  compare=1
  pairs=${3:-3}
  repeats=1
elif [[ ${2:-} == --passes ]]; then
  passes=1
  pairs=${3:-5}
  repeats=1
elif [[ ${2:-} == --video ]]; then
  video=1
  pairs=${3:-5}
  repeats=1
else
  repeats=${2:-3}
  [[ -n ${3:-} ]] && export ARTICULA_GL=$3
fi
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

# Wall seconds of one `articula render` (the output folder removed before and after), into PNG
# frames or, with RENDER_TO=NAME, into "$out/NAME".
render_seconds() {
  rm -rf "$out"
  local a b
  a=$(now)
  "$articula" render "$@" --allow-path "$data" -o "$out/${RENDER_TO:-frame_####.png}" -q
  b=$(now)
  rm -rf "$out"
  echo "$a $b" | awk '{printf "%.4f\n", $2 - $1}'
}

# The header line of a render: "articula: SCENE: N of M frames at WxH on BACKEND, [DEVICE, ]GL_RENDERER".
header_line() {
  rm -rf "$out"
  "$articula" render "$scene" --allow-path "$data" -o "$out/frame_####.png" --frames 0 --size 64x64 "$@" 2>&1 |
    grep -m1 "^articula: $scene:"
  rm -rf "$out"
}

echo "## Machine"
echo
echo "- CPU: $(lscpu | sed -n 's/^Model name:[[:space:]]*//p'), nproc $(nproc)"
if ((compare)); then
  for backend in egl-surfaceless osmesa; do echo "- $backend: \`$(header_line --gl "$backend")\`"; done
elif ((video)); then
  echo "- GL back end (${ARTICULA_GL:-auto}), articula's first line: \`$(header_line)\`"
  echo "- ffmpeg: $(ffmpeg -hide_banner -version 2>/dev/null | head -n 1 || echo missing)"
else
  echo "- GL back end (${ARTICULA_GL:-auto}), articula's first line: \`$(header_line)\`"
fi
echo "- Mesa: $(dpkg-query -W -f='${Version}' libegl-mesa0 2>/dev/null || echo unknown)"
echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC'), load average at start: $(load)"
echo

if ((compare)); then
  # Frames/s of one whole process and the median time to the first PNG, for one back end.
  whole_fps() { render_seconds "$scene" --frames "0-$((frames - 1))" --size "$size" --aa msaa --gl "$1" |
    awk -v n="$frames" '{printf "%.2f\n", n / $1}'; }
  first_png() { for _ in $(seq 5); do render_seconds "$scene" --frames 0 --size "$size" --aa msaa --gl "$1"; done | median; }
  declare -A fps ttf
  for pair in $(seq "$pairs"); do
    for backend in egl-surfaceless osmesa; do
      fps[$backend]+="$(whole_fps "$backend") "
      ttf[$backend]+="$(first_png "$backend") "
    done
    echo "pair $pair done, load $(load)" >&2
  done
  summary() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.2f (%.2f-%.2f)", m, a[1], a[NR]}'; }
  echo "## EGL surfaceless vs OSMesa: $pairs alternated pairs, $frames frames at $size, msaa (median (range) over the pairs)"
  echo
  echo "| back end | whole process (frames/s) | time to the first PNG (s) | runs (frames/s) |"
  echo "|---|---|---|---|"
  for backend in egl-surfaceless osmesa; do
    echo "| $backend | $(summary <<<"${fps[$backend]}") | $(summary <<<"${ttf[$backend]}") | ${fps[$backend]% } |"
  done
  echo
  echo "Load average at the end: $(load)"
  exit 0
fi

if ((passes)); then
  ((have_stages)) || { echo "render.sh: --passes needs $stages" >&2; exit 2; }
  echo "## Passes: colour alone vs --pass color,depth,ids, $frames frames at $size, msaa, $pairs alternated pairs"
  echo
  line=$("$stages" passes "$scene" "$size" msaa "$frames" "$pairs" "$data" color,depth,ids)
  f() { echo "$line" | field "$1"; }
  cost() { awk -v c="$(f "$1")" -v a="$(f "$1_min")" -v b="$(f "$1_max")" 'BEGIN {printf "%+.0f%% (%+.0f to %+.0f%%)", 100 * c, 100 * a, 100 * b}'; }
  whole_seconds() { render_seconds "$scene" --frames "0-$((frames - 1))" --size "$size" --aa msaa "$@"; }
  colour_runs="" passes_runs="" pair_costs=""
  for pair in $(seq "$pairs"); do
    if ((pair % 2)); then
      a=$(whole_seconds); b=$(whole_seconds --pass color,depth,ids)
    else
      b=$(whole_seconds --pass color,depth,ids); a=$(whole_seconds)
    fi
    colour_runs+="$a " passes_runs+="$b " pair_costs+="$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.4f", b / a - 1}') "
    echo "whole-process pair $pair done, load $(load)" >&2
  done
  colour_s=$(tr ' ' '\n' <<<"$colour_runs" | grep . | median)
  passes_s=$(tr ' ' '\n' <<<"$passes_runs" | grep . | median)
  whole_cost=$(tr ' ' '\n' <<<"$pair_costs" | grep . | sort -g | awk '{a[NR]=$1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%+.0f%% (%+.0f to %+.0f%%)", 100 * m, 100 * a[1], 100 * a[NR]}')
  echo "| measurement | colour alone (frames/s) | colour + depth + ids (frames/s) | cost (range over the pairs) |"
  echo "|---|---|---|---|"
  echo "| render only (pose, draw, read back) | $(f render_color_fps) | $(f render_passes_fps) | $(cost render_cost) |"
  echo "| end to end (the CLI's loop, encoder and files) | $(f e2e_color_fps) | $(f e2e_passes_fps) | $(cost e2e_cost) |"
  echo "| whole process (\`articula render\`, median of $pairs) | $(awk -v n="$frames" -v s="$colour_s" 'BEGIN {printf "%.2f", n / s}') | $(awk -v n="$frames" -v s="$passes_s" 'BEGIN {printf "%.2f", n / s}') | $whole_cost |"
  echo
  echo "One frame's PNGs, one thread, median of 5 (ms, KiB):"
  echo
  echo "| image | size | zlib level | filter | encode (ms) | size (KiB) |"
  echo "|---|---|---|---|---|---|"
  "$stages" png "$scene" "$size" "$data" passes | grep -E '^\| (colour|depth|ids) \| [^|]* \| 1 \| None'
  echo
  echo "Load average at the end: $(load)"
  exit 0
fi

if ((video)); then
  ((have_stages)) || { echo "render.sh: --video needs $stages" >&2; exit 2; }
  echo "## Video: render only vs to a video file, $frames frames, msaa, $pairs alternated pairs"
  echo
  echo "| output | size | render only (frames/s) | to the file (frames/s) | to the file / render only (range over the pairs) | file (KiB) |"
  echo "|---|---|---|---|---|---|"
  for format in mp4 webm apng gif; do
    format_size=$size
    [[ $format == gif ]] && format_size=640x360
    line=$("$stages" video "$scene" "$format_size" msaa "$frames" "$pairs" "$data" "$format")
    f() { echo "$line" | field "$1"; }
    ratio=$(awk -v r="$(f ratio)" -v a="$(f ratio_min)" -v b="$(f ratio_max)" 'BEGIN {printf "%.0f%% (%.0f-%.0f%%)", 100 * r, 100 * a, 100 * b}')
    echo "| .$format | $format_size | $(f render_fps) | $(f video_fps) | $ratio | $(f video_kib) |"
    echo "$format done, load $(load)" >&2
  done
  echo
  whole_seconds() { render_seconds "$scene" --frames "0-$((frames - 1))" --size "$size" --aa msaa; }
  frames_runs="" video_runs="" pair_ratios=""
  for pair in $(seq "$pairs"); do
    if ((pair % 2)); then
      a=$(whole_seconds); b=$(RENDER_TO=clip.mp4 whole_seconds)
    else
      b=$(RENDER_TO=clip.mp4 whole_seconds); a=$(whole_seconds)
    fi
    frames_runs+="$a " video_runs+="$b " pair_ratios+="$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.4f", a / b}') "
    echo "whole-process pair $pair done, load $(load)" >&2
  done
  spread() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {m = NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2; printf "%.0f%% (%.0f-%.0f%%)", 100 * m, 100 * a[1], 100 * a[NR]}'; }
  fps_of() { tr ' ' '\n' | grep . | median | awk -v n="$frames" '{printf "%.2f", n / $1}'; }
  echo "Whole \`articula render\` process, $size, msaa, $frames frames (median of $pairs; start-up included):"
  echo
  echo "| PNG frames (frames/s) | clip.mp4 (frames/s) | clip.mp4 / PNG frames (range over the pairs) |"
  echo "|---|---|---|"
  echo "| $(fps_of <<<"$frames_runs") | $(fps_of <<<"$video_runs") | $(spread <<<"$pair_ratios") |"
  echo
  echo "Load average at the end: $(load)"
  exit 0
fi

echo "## Frames/s: $frames frames at $size, shadows on, PNG level 1, no filter"
echo
echo "Render only and end to end are timed in one bench_render_stages process, $repeats alternated pairs"
echo "(medians; the ratio's range over the pairs in brackets). The whole process is \`articula render\`"
echo "from start to exit (start-up included), median of $repeats."
echo
echo "| AA | render only (frames/s) | end to end (frames/s) | end to end / render only | encode only, the CLI's threads (frames/s) | encode, 1 thread (ms/frame) | whole process (frames/s) | PNG KiB | load |"
echo "|---|---|---|---|---|---|---|---|---|"
for aa in none msaa fxaa; do
  e2e=$(for _ in $(seq "$repeats"); do render_seconds "$scene" --frames "0-$((frames - 1))" --size "$size" --aa "$aa"; done | median)
  process_fps=$(awk -v n="$frames" -v s="$e2e" 'BEGIN {printf "%.2f", n / s}')
  if ((have_stages)); then
    line=$("$stages" stages "$scene" "$size" "$aa" "$frames" "$repeats" "$data")
    f() { echo "$line" | field "$1"; }
    ratio=$(awk -v r="$(f ratio)" -v a="$(f ratio_min)" -v b="$(f ratio_max)" 'BEGIN {printf "%.0f%% (%.0f-%.0f%%)", 100 * r, 100 * a, 100 * b}')
    echo "| $aa | $(f render_fps) | $(f e2e_fps) | $ratio | $(f encode_fps) ($(f encoder_threads) threads) | $(f encode1_ms) | $process_fps | $(f png_kib) | $(load) |"
  else
    echo "| $aa | - | - | - | - | - | $process_fps | - | $(load) |"
  fi
done
echo

echo "## Time to the first PNG (process start to exit, --frames 0, $size; median of 10)"
echo
echo "| AA | median (s) | load |"
echo "|---|---|---|"
for aa in none msaa fxaa; do
  ttf=$(for _ in $(seq 10); do render_seconds "$scene" --frames 0 --size "$size" --aa "$aa"; done | median)
  echo "| $aa (reference arm) | $ttf | $(load) |"
done
default_scene=$(cd "$here/.." && pwd)/scenes/ur5.yaml
ttf=$(for _ in $(seq 10); do
  rm -rf "$out"; a=$(now)
  "$articula" render "$default_scene" --allow-path "$(dirname "$default_scene")/../assets" -o "$out/frame_####.png" --frames 0 -q
  b=$(now); echo "$a $b" | awk '{printf "%.4f\n", $2 - $1}'
done | median)
rm -rf "$out"
echo "| msaa (default scene, scenes/ur5.yaml) | $ttf | $(load) |"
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

# A GPU: only where gl-info finds a hardware EGL device (llvmpipe takes minutes at 4K).
if "$articula" gl-info --json | grep -q '"device": "EGL device [0-9]* (hardware'; then
  gpu_data=$build/bench-data-1m
  python3 "$here/make_heavy_arm" "$gpu_data" --segments 416 >&2  # 6 x 172 224 = 1 033 344 triangles
  echo "## GPU: \`$(header_line --gl egl-device)\`"
  echo
  echo "4x MSAA, $frames frames, whole process (start-up included), median of $repeats; time to the first PNG, median of 5."
  echo
  echo "| triangles per frame | size | whole process (frames/s) | time to the first PNG (s) | load |"
  echo "|---|---|---|---|---|"
  for triangles in 96768 1033344; do
    if [[ $triangles == 96768 ]]; then gpu_scene=$scene; gpu_allow=$data; else gpu_scene=$gpu_data/heavy_arm.yaml; gpu_allow=$gpu_data; fi
    for gpu_size in 1920x1080 3840x2160; do
      gpu_seconds() { rm -rf "$out"; local a b; a=$(now)
        "$articula" render "$gpu_scene" --allow-path "$gpu_allow" -o "$out/frame_####.png" --size "$gpu_size" --aa msaa --gl egl-device -q "$@"
        b=$(now); rm -rf "$out"; echo "$a $b" | awk '{printf "%.4f\n", $2 - $1}'; }
      whole=$(for _ in $(seq "$repeats"); do gpu_seconds --frames "0-$((frames - 1))"; done | median)
      first=$(for _ in $(seq 5); do gpu_seconds --frames 0; done | median)
      echo "| $triangles | $gpu_size | $(awk -v n="$frames" -v s="$whole" 'BEGIN {printf "%.2f", n / s}') | $first | $(load) |"
    done
  done
  echo
else
  echo "No hardware EGL device here (\`articula gl-info\`): the GPU section is skipped."
  echo
fi
echo "Load average at the end: $(load)"
