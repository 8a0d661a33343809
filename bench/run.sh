#!/bin/sh
# run.sh BUILD_DIR [RUNS] [FRAMES]: run each workload with ilumina, with
# Mesa's llvmpipe and (as a reference point) Mesa's softpipe, RUNS rounds,
# each round running every workload on all three in turn (so that a change
# in the machine's load falls on all of them), and print the median
# milliseconds per frame and the ratios. softpipe is slow: it draws a tenth
# of the frames (at least one). Absolute times on shared machines are
# noise; the ratios, measured side by side, are the result. The ratio is
# ilumina's time over llvmpipe's: below 1 ilumina is faster.
# Where .venv-mujoco exists (tools/test.sh makes it), MuJoCo's frames join
# the workloads (bench/mujoco_frame.py: mujoco_640x480, shadows and a
# reflective floor through mujoco.Renderer, and dmc_84x84, dm_control's
# cartpole at 84x84 as reinforcement learning renders it), run with
# MUJOCO_GL=osmesa on ilumina's libOSMesa (LD_LIBRARY_PATH) and on Debian's;
# a frame MuJoCo cannot render on a library shows as "failed" there.
set -eu
build=$1 runs=${2:-5} frames=${3:-20}
il=$build/bin/bench_ilumina mesa=$build/bin/bench_mesa
workloads="immediate list immediate_unlit list_unlit mesh8 mesh1 fill lists_flat textured_fog"
here=$(cd "$(dirname "$0")" && pwd)
mjpython=$here/../.venv-mujoco/bin/python
if [ -x "$mjpython" ]; then
    workloads="$workloads mujoco_640x480 dmc_84x84"
fi
lib=$(cd "$build/lib" && pwd)
# run SIDE WORKLOAD FRAMES: one run, its "WORKLOAD ms" line
run() {
    case $2 in
    mujoco_*|dmc_*)
        case $1 in
        il) LD_LIBRARY_PATH=$lib MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa "$mjpython" "$here/mujoco_frame.py" "$2" "$3" 2>/dev/null ;;
        mesa) env -u LD_LIBRARY_PATH MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa "$mjpython" "$here/mujoco_frame.py" "$2" "$3" 2>/dev/null ;;
        soft) env -u LD_LIBRARY_PATH GALLIUM_DRIVER=softpipe MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa "$mjpython" "$here/mujoco_frame.py" "$2" "$3" 2>/dev/null ;;
        esac ;;
    *)
        case $1 in
        il) "$il" "$2" "$3" ;;
        mesa) "$mesa" "$2" "$3" ;;
        soft) GALLIUM_DRIVER=softpipe "$mesa" "$2" "$3" ;;
        esac ;;
    esac
}
soft_frames=$(( frames / 10 > 0 ? frames / 10 : 1 ))
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the median of the numbers read ("failed" runs left out), or "failed"
median() { grep -E '^[0-9.]+$' | sort -n | awk '{ a[NR] = $1 } END { if (NR == 0) print "failed"; else print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
echo "$(nproc) cores; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $runs rounds of $frames frames (softpipe $soft_frames), interleaved"
for r in $(seq "$runs"); do
    for w in $workloads; do
        run il "$w" "$frames" | awk '{ print $2 }' >> "$tmp/il.$w"
        run mesa "$w" "$frames" | awk '{ print $2 }' >> "$tmp/mesa.$w"
        run soft "$w" "$soft_frames" | awk '{ print $2 }' >> "$tmp/soft.$w"
    done
done
printf '%-14s %12s %12s %12s %17s\n' workload ilumina_ms llvmpipe_ms softpipe_ms ilumina/llvmpipe
for w in $workloads; do
    a=$(median < "$tmp/il.$w") b=$(median < "$tmp/mesa.$w") c=$(median < "$tmp/soft.$w")
    printf '%-14s %12s %12s %12s %17s\n' "$w" "$a" "$b" "$c" "$(awk -v a="$a" -v b="$b" 'BEGIN { if (a == "failed" || b == "failed") print "-"; else printf "%.2f", a / b }')"
done
