#!/usr/bin/env bash
# The GPU-machine batch: verify on the vendor driver, render and bench timings,
# and the piglit execution run with the GL back end.  Run from the repository
# root on a machine where moderngl, glcontext, lark and pillow import and EGL
# reaches the GPU; results go under $1 (default ./device-out).
#
#   GLSLX_PIGLIT=DIR bash benchmarks/device_batch.sh OUTDIR "1x NVIDIA H100"
set -u
out=${1:-device-out}
note=${2:-GPU machine}
mkdir -p "$out"
export PYTHONUNBUFFERED=1
log="$out/log.txt"
step() { echo "== $* ($(date +%T))" | tee -a "$log"; }

step renderer
python3 - <<'PY' 2>&1 | tee -a "$log"
from glslx.gl.context import shared_context, describe
print(describe(shared_context()))
PY

mkdir -p /tmp/verify /tmp/bench
for program in lambert phong; do
    step "verify $program"
    python3 -m glslx verify "corpus/lambert/$program.vert" "corpus/lambert/$program.frag" \
        --out "/tmp/verify/$program" --json > "/tmp/verify/$program.json" 2>>"$log"
    echo "exit $?" | tee -a "$log"
    cat "/tmp/verify/$program.json" >> "$log"
done
tar czf "$out/verify.tgz" -C /tmp verify

step "render.py"
python3 benchmarks/render.py --device-note "$note" --no-write 2>&1 | tee "$out/render.txt" >> "$log"

step "bench_gpu.py"
timeout 200 python3 benchmarks/bench_gpu.py --device-note "$note" --out /tmp/bench \
    --no-results-md > "$out/bench.txt" 2>> "$log"
echo "exit $?" | tee -a "$log"
cp benchmarks/RESULTS.md /tmp/bench/ 2>/dev/null
tar czf "$out/bench.tgz" -C /tmp bench

if [ -n "${GLSLX_PIGLIT:-}" ]; then
    step "shader-test gl"
    find "$GLSLX_PIGLIT" -path '*/execution/*' -name '*.shader_test' | sort > /tmp/tests.txt
    timeout "${SHADER_TEST_TIMEOUT:-240}" python3 -m glslx shader-test --backend gl --json -j 12 $(cat /tmp/tests.txt) \
        > "$out/shader-test-gl.jsonl" 2>> "$log"
    echo "exit $?" | tee -a "$log"
fi
step done
