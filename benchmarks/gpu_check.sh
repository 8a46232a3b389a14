#!/usr/bin/env bash
# The GPU path in one short run (issue 19, item 6): on a machine with a CUDA GPU, from the
# repository root:
#
#     bash benchmarks/gpu_check.sh            # writes runs/gpu/gpu_check.md + JSON files
#
# It installs what it needs into a fresh virtualenv (torch from the default index, which
# ships CUDA builds, plus this package), checks that torch sees the GPU, then runs
# `echoagent bench` on CUDA for the paper-shaped model (--preset paper, random init) and
# the shipped tiny model, 1/8/32/64 batched sessions, with the per-stage limits table
# (FLOPs and matmul traffic against a 4096^3 matmul measured on the same GPU). Budget: a
# few minutes after the install. Nothing here needs network access except the install;
# set ECHOAGENT_GPU_PY to an existing Python with torch+CUDA to skip it.
set -euo pipefail

OUT=${OUT_DIR:-runs/gpu}
STEPS=${STEPS:-30}
SESSIONS=${SESSIONS:-1,8,32,64}
mkdir -p "$OUT"

if [[ -n "${ECHOAGENT_GPU_PY:-}" ]]; then
    PY=$ECHOAGENT_GPU_PY
else
    VENV=${VENV:-.venv-gpu}
    if [[ ! -x "$VENV/bin/python" ]]; then
        python3 -m venv "$VENV"
        "$VENV/bin/pip" install -q --upgrade pip
        "$VENV/bin/pip" install -q torch  # the default index's Linux wheel is a CUDA build
    fi
    "$VENV/bin/pip" install -q -e .
    PY=$VENV/bin/python
fi

"$PY" - <<'EOF'
import sys
import torch
if not torch.cuda.is_available():
    sys.exit(f"no CUDA GPU visible to torch {torch.__version__}")
print(f"torch {torch.__version__}, CUDA {torch.version.cuda}, {torch.cuda.get_device_name(0)}")
EOF

run() {  # name, then echoagent bench arguments
    local name=$1; shift
    echo "== $name: echoagent bench $*"
    "$PY" -m echoagent.cli bench --device cuda --steps "$STEPS" --sessions "$SESSIONS" \
        --json "$OUT/$name.json" "$@" | tee "$OUT/$name.md"
}

run paper --preset paper --weights random
run tiny --preset tiny
run tiny-reference --preset tiny --reference --no-limits --sessions 1

{
    echo "# GPU check ($(date -u +%Y-%m-%dT%H:%MZ))"
    echo
    "$PY" -c "import torch; print(f'{torch.cuda.get_device_name(0)}, torch {torch.__version__}, CUDA {torch.version.cuda}')"
    for name in paper tiny tiny-reference; do
        echo
        echo "## $name"
        echo
        cat "$OUT/$name.md"
    done
    echo
    "$PY" - "$OUT" <<'EOF'
import json, sys
from pathlib import Path
for name in ("paper", "tiny"):
    runs = json.loads((Path(sys.argv[1]) / f"{name}.json").read_text())["runs"]
    fit = [r["sessions"] for r in runs if r["realtime"]]
    print(f"- {name}: sessions per GPU (batched, tick p99 < 266.7 ms): at least "
          f"{max(fit) if fit else 0} (counts tried: {', '.join(str(r['sessions']) for r in runs)})")
EOF
} > "$OUT/gpu_check.md"
echo "wrote $OUT/gpu_check.md"
