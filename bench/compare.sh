#!/usr/bin/env bash
# bench/compare.sh: baft against Mesa's llvmpipe, side by side, on the scenes
# of bench/scenes/ (see bench/README.md).
#
#   bash bench/compare.sh
#
# 1. builds bench/llvmpipe/build/bench (make) and baft (cargo build --release -p baft-cli);
# 2. checks that both draw the same pictures: renders frame CHECK_FRAME of each scene
#    with both and prints the PSNR between them;
# 3. for each scene and thread count, runs both renderers RUNS times, alternating, and
#    prints the medians of their frames/s and the ratio baft / llvmpipe.
#
# Environment (defaults in brackets):
#   SCENES       scenes to run ["cube fill triangles spot"]
#   THREADS      thread counts ["1 2"]: N means `baft --threads N` against LP_NUM_THREADS=N,
#                except 1, which is against LP_NUM_THREADS=0 (llvmpipe then rasterizes on
#                the calling thread, as baft does with one thread); B:L pairs baft
#                --threads B with LP_NUM_THREADS=L explicitly (e.g. 1:1)
#   RUNS         runs per renderer, scene and thread count [5]
#   FRAMES       frames per run, for every scene [per scene: cube 120, fill 10,
#                triangles 60, spot 80: about a second or more for llvmpipe, a few for baft]
#   SIZE         WxH [1920x1080]
#   CHECK_FRAME  the frame whose pictures are compared [10]; CHECK_FRAME=none skips it
#   SCALING_SCENE  the scene whose 1 -> 2 thread speed-up is measured, in pairs of runs [cube];
#                none skips it
#   BAFT         the baft executable [target/release/baft, built first]; given, nothing
#                is built; BAFT=none runs llvmpipe only
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(dirname "$HERE")
SCENES=${SCENES:-cube fill triangles spot}
THREADS=${THREADS:-1 2}
RUNS=${RUNS:-5}
SIZE=${SIZE:-1920x1080}
CHECK_FRAME=${CHECK_FRAME:-10}
GL="$HERE/llvmpipe/build/bench"
export GALLIUM_DRIVER=llvmpipe

default_frames() {
    case $1 in
        cube) echo 120 ;;
        fill) echo 10 ;;
        triangles) echo 60 ;;
        spot) echo 80 ;;
        *) echo 30 ;;
    esac
}

# The frames/s figure of a benchmark's output: its last line is
# "<scene>: <F> frames/s, <M> Mpixels/s".
frames_per_second() {
    local last
    last=$(tail -n 1 <<<"$1")
    if [[ $last =~ :\ ([0-9]+(\.[0-9]+)?)\ frames/s ]]; then
        echo "${BASH_REMATCH[1]}"
    else
        echo "compare.sh: unexpected last line: '$last'" >&2
        exit 1
    fi
}

median() { # numbers as arguments
    (($#)) || { echo -; return; }
    printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END {
        if (NR == 0) print "-"; else if (NR % 2) print v[(NR + 1) / 2];
        else printf "%.2f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# ---------------------------------------------------------------------------
# build
# ---------------------------------------------------------------------------
echo "== build"
make -s -C "$HERE/llvmpipe"
if [[ -z ${BAFT:-} ]]; then
    (cd "$ROOT" && cargo build --release -p baft-cli --quiet)
    BAFT="$ROOT/target/release/baft"
fi
if [[ $BAFT != none ]] && ! "$BAFT" bench --help >/dev/null 2>&1; then
    echo "compare.sh: '$BAFT bench' does not run" >&2
    exit 1
fi

echo
echo "== machine"
echo "date:    $(date -u +%FT%TZ)"
echo "host:    $(uname -srm), $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min)"
echo "mesa:    $(LP_NUM_THREADS=0 "$GL" cube --size 64x64 --frames 1 | head -n 1 | sed 's/^# //; s/, 64x64.*//')"
[[ $BAFT != none ]] && echo "baft:    $BAFT ($("$BAFT" --version 2>/dev/null || echo '?'))"

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# ---------------------------------------------------------------------------
# the same pictures?
# ---------------------------------------------------------------------------
if [[ $CHECK_FRAME != none && $BAFT != none ]]; then
    echo
    echo "== agreement: frame $CHECK_FRAME at $SIZE, baft render vs llvmpipe (PSNR; >= 30 dB expected)"
    for s in $SCENES; do
        "$BAFT" render "$HERE/scenes/$s.toml" --frame "$CHECK_FRAME" --size "$SIZE" -o "$TMP/baft_$s.png" >/dev/null
        LP_NUM_THREADS=2 "$GL" "$s" --size "$SIZE" --frames $((CHECK_FRAME + 1)) --out "$TMP/gl_$s.png" >/dev/null
        printf '%-10s %s\n' "$s" "$(python3 "$HERE/psnr.py" "$TMP/baft_$s.png" "$TMP/gl_$s.png")"
    done
fi

# ---------------------------------------------------------------------------
# speed
# ---------------------------------------------------------------------------
echo
echo "== commands (each run $RUNS times, baft and llvmpipe alternating; medians below)"
RESULTS=() RAW=()
for s in $SCENES; do
    frames=${FRAMES:-$(default_frames "$s")}
    for t in $THREADS; do
        if [[ $t == *:* ]]; then
            bt=${t%%:*} lt=${t##*:}
        else
            bt=$t lt=$t
            [[ $t == 1 ]] && lt=0
        fi
        baft_cmd=("$BAFT" bench "$HERE/scenes/$s.toml" --size "$SIZE" --frames "$frames" --threads "$bt")
        gl_cmd=("$GL" "$s" --size "$SIZE" --frames "$frames")
        [[ $BAFT != none ]] && echo "${baft_cmd[*]}"
        echo "LP_NUM_THREADS=$lt ${gl_cmd[*]}"
        b=() g=()
        for ((r = 1; r <= RUNS; r++)); do
            if [[ $BAFT != none ]]; then
                b+=("$(frames_per_second "$("${baft_cmd[@]}")")")
            fi
            g+=("$(frames_per_second "$(LP_NUM_THREADS=$lt "${gl_cmd[@]}")")")
        done
        bm=$(median "${b[@]}") gm=$(median "${g[@]}")
        ratio=-
        [[ $bm != - ]] && ratio=$(awk -v a="$bm" -v b="$gm" 'BEGIN { printf "%.2f", a / b }')
        RESULTS+=("$(printf '%-10s %7s %14s %11s %14s %8s' "$s" "$bt" "$lt" "$bm" "$gm" "$ratio")")
        RAW+=("$(printf '%-10s %7s %14s   baft: %s   llvmpipe: %s' "$s" "$bt" "$lt" "${b[*]:--}" "${g[*]}")")
    done
done

echo
echo "== every run, frames/s"
printf '%-10s %7s %14s\n' scene threads LP_NUM_THREADS
printf '%s\n' "${RAW[@]}"
echo
echo "== frames/s at $SIZE, medians of $RUNS runs (ratio = baft / llvmpipe); load now $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-10s %7s %14s %11s %14s %8s\n' scene threads LP_NUM_THREADS baft llvmpipe ratio
printf '%s\n' "${RESULTS[@]}"

# ---------------------------------------------------------------------------
# thread scaling
# ---------------------------------------------------------------------------
# 1 -> 2 threads on SCALING_SCENE, measured in pairs run back to back (1 thread,
# then 2), so that each ratio compares runs of the same moment of a machine
# whose speed drifts; the median of the pairs' ratios. llvmpipe's own, alike.
SCALING_SCENE=${SCALING_SCENE:-cube}
if [[ $SCALING_SCENE != none && $BAFT != none ]]; then
    frames=${FRAMES:-$(default_frames "$SCALING_SCENE")}
    b=() g=()
    for ((r = 1; r <= RUNS; r++)); do
        one=$(frames_per_second "$("$BAFT" bench "$HERE/scenes/$SCALING_SCENE.toml" --size "$SIZE" --frames "$frames" --threads 1)")
        two=$(frames_per_second "$("$BAFT" bench "$HERE/scenes/$SCALING_SCENE.toml" --size "$SIZE" --frames "$frames" --threads 2)")
        b+=("$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2f", a / b }')")
        one=$(frames_per_second "$(LP_NUM_THREADS=0 "$GL" "$SCALING_SCENE" --size "$SIZE" --frames "$frames")")
        two=$(frames_per_second "$(LP_NUM_THREADS=2 "$GL" "$SCALING_SCENE" --size "$SIZE" --frames "$frames")")
        g+=("$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2f", a / b }')")
    done
    echo
    echo "== 1 -> 2 threads on $SCALING_SCENE at $SIZE: frames/s with 2 over frames/s with 1, $RUNS pairs run back to back"
    echo "baft:     $(median "${b[@]}")   (pairs: ${b[*]})"
    echo "llvmpipe: $(median "${g[@]}")   (pairs: ${g[*]}; LP_NUM_THREADS=2 over 0)"
fi
