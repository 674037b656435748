#!/usr/bin/env bash
# The GPU machine's benchmark run, in the order the reports need it, each step only if its
# estimate fits in what is left of the time budget (a GPU machine is often lent for minutes):
# issue-16 lighting and shadows first, then the whole frame, the street, deferred shading,
# SSR, the street without levels of detail, the small streets, MSAA 4x.
#
#   scripts/bench_gpu.sh CLIPHUD MAKE_STREET OUT [BUDGET_S]
#
# CLIPHUD and MAKE_STREET are the built binaries (build/release/app/cliphud,
# build/release/scripts/make_street); OUT receives one folder per step, each step's log,
# steps.txt (exit code and seconds of each) and, where nvidia-smi exists, the card's
# description and its clocks every half second (clock.csv) to label the figures with.
set -uo pipefail
if [ $# -lt 3 ]; then
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
fi
cliphud=$1 make_street=$2 out=$3 budget=${4:-1800}
for tool in "$cliphud" "$make_street"; do
    [ -x "$tool" ] || { echo "bench_gpu: $tool is not an executable (build it first)" >&2; exit 2; }
done
mkdir -p "$out/streets" || exit 2
start=$(date +%s)
left() { echo $((budget - ($(date +%s) - start))); }
step() { # step NAME ESTIMATE_S COMMAND...
    local name=$1 estimate=$2 remaining t0 rc
    shift 2
    remaining=$(left)
    if [ "$remaining" -lt "$estimate" ]; then
        echo "$name skipped: $remaining s left, it needs about $estimate" | tee -a "$out/steps.txt"
        return
    fi
    t0=$(date +%s)
    timeout $((remaining - 5)) "$@" >"$out/$name.log" 2>&1
    rc=$?
    echo "$name exit $rc, $(($(date +%s) - t0)) s" | tee -a "$out/steps.txt"
}

clock_pid=
if command -v nvidia-smi >/dev/null; then
    nvidia-smi -q >"$out/gpu.txt" 2>&1
    nvidia-smi --query-gpu=timestamp,name,clocks.sm,clocks.mem,clocks.max.sm,power.draw,temperature.gpu,pstate,utilization.gpu \
        --format=csv -lms 500 >"$out/clock.csv" 2>&1 &
    clock_pid=$!
fi
"$cliphud" info >"$out/info.txt" 2>&1

# The streets of the size sweep (frame.md, Street scale): generated, never committed.
for length in 125 250 500 1000 2000; do
    street=$out/streets/street_${length}m.glb
    [ -f "$street" ] || "$make_street" --length $length --buildings $((length * 2 / 5)) \
        --vehicles $((length * 2)) --lamps $length "$street" >/dev/null || exit 1
done
s=$out/streets

step lights 60 "$cliphud" bench lights --out "$out/lights"
step shadows 90 "$cliphud" bench shadows --out "$out/shadows"
step frame 60 "$cliphud" bench frame --objects 0,1000 --msaa 1 --out "$out/frame"
step street 60 "$cliphud" bench frame --scene "$s/street_1000m.glb" --scene "$s/street_2000m.glb" \
    --sizes 1920x1080 --objects 0 --msaa 1 --frames 6 --out "$out/street"
step deferred 60 "$cliphud" bench frame --objects 0,1000 --msaa 1 --set render.shading=deferred \
    --out "$out/deferred"
step ssr 40 "$cliphud" bench ssr --only 'hiz 64 thick 0.6, half' --only planar --out "$out/ssr"
step street_finest 40 "$cliphud" bench frame --scene "$s/street_1000m.glb" \
    --sizes 1920x1080 --objects 0 --msaa 1 --frames 6 --set render.lod=false \
    --out "$out/street_finest"
step street_small 60 "$cliphud" bench frame --scene "$s/street_125m.glb" \
    --scene "$s/street_250m.glb" --scene "$s/street_500m.glb" --sizes 1920x1080 \
    --objects 0 --msaa 1 --frames 6 --out "$out/street_small"
step msaa 60 "$cliphud" bench frame --objects 0,1000 --msaa 4 --out "$out/msaa"

[ -n "$clock_pid" ] && kill "$clock_pid" 2>/dev/null
cat "$out/steps.txt"
