#!/usr/bin/env bash
# One lent-GPU call: render a dataset, continue training the detector on the GPU, score it, and leave
# the checkpoint and logs in $OUT; all inside DEADLINE_S seconds (a device command may run 10 minutes).
#
#   Here, once (the GPU machine has torch, numpy and OpenCV but no msgspec, and no network):
#     echo /.whl/ >> .git/info/exclude
#     python3 -m pip download --no-deps --only-binary=:all: --python-version 3.12 --implementation cp \
#         --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 -d .whl msgspec==0.23.0
#   Then the device call: command `bash tools/gpu_train.sh`, carry [".whl"], timeout_s 600.
#   Back here: python -m tools.export_detector --checkpoint <files_at>/run.pt --out services/vision/models
#
# Settings (environment): HW (model input, default the shipped 384,640), COUNT (training renders),
# INIT (checkpoint to continue; empty: from scratch with WIDTHS), WIDEN (widths to widen INIT to first,
# keeping what it computes: tools/widen_detector.py; e.g. 16,32,64,128,192), BATCH, CROP_BATCH, LR,
# DEADLINE_S, DEVICE (cpu for a dry run of the script on a machine without a GPU).
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)
OUT=${OUT:-/tmp/gpu_train_out}
HW=${HW:-384,640}
COUNT=${COUNT:-16000}
INIT=${INIT-tools/checkpoints/marvin_det_run5.pt}
WIDTHS=${WIDTHS:-16,32,48,96,128}
WIDEN=${WIDEN:-}
BATCH=${BATCH:-128}
CROP_BATCH=${CROP_BATCH:-256}
LR=${LR:-1.5e-3}
DEADLINE_S=${DEADLINE_S:-540}
EVAL_RESERVE_S=${EVAL_RESERVE_S:-75}
DEVICE=${DEVICE:-cuda}
DATA=${DATA:-/tmp/gpu_train_ds}
export PYTHONUNBUFFERED=1 OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1  # one core per rendering process
mkdir -p "$OUT"

if ! python3 -c "import msgspec" 2>/dev/null; then
    ls .whl/msgspec-*.whl >/dev/null 2>&1 || { echo "no msgspec here and no .whl/msgspec-*.whl: see the header" >&2; exit 2; }
    # a wheel is a zip archive: unpacked onto the path it imports, with no pip needed
    python3 -c "import sys, zipfile; [zipfile.ZipFile(w).extractall('/tmp/site') for w in sys.argv[1:]]" .whl/msgspec-*.whl
    export PYTHONPATH=/tmp/site
fi
if [ "$DEVICE" = cuda ]; then
    python3 -c "import torch; assert torch.cuda.is_available(), 'torch sees no GPU'; print(torch.__version__, torch.cuda.get_device_name())"
fi

cores=$(nproc)
if [ -n "$WIDEN" ]; then
    [ -n "$INIT" ] || { echo "WIDEN needs an INIT checkpoint to widen" >&2; exit 2; }
    # a wider network that starts at INIT's accuracy: a 9-minute call could not train one from scratch
    python3 -m tools.widen_detector --checkpoint "$INIT" --widths "$WIDEN" --out "$OUT/init_widened.pt"
    INIT="$OUT/init_widened.pt"
fi
train_args=(--gains 0.1,0.7,0.15 --class-weights 1,1,3,2 --obj-iou-ratio 0.6 --crop 256,320)
init_args=()
[ -n "$INIT" ] && init_args=(--init "$INIT")
# Pre-flight, 30 s or so: train a few steps on a few renders and score them, so a broken GPU path fails
# before the long render.
python3 -m tools.gen_dataset --split train --count 64 --workers "$cores" --input-hw "$HW" --out "$DATA.preflight"
python3 -m tools.train_detector --device "$DEVICE" --data "$DATA.preflight" --minutes 2 --max-steps 4 \
    "${init_args[@]}" --widths "$WIDTHS" --batch 8 --crop-batch 8 "${train_args[@]}" --out "$DATA.preflight/run.pt"
python3 -m tools.gen_dataset --split heldout --count 16 --workers "$cores" --input-hw "$HW" --out "$DATA.preflight"
python3 -m tools.eval_detector --checkpoint "$DATA.preflight/run.pt" --data "$DATA.preflight" --skip-campaign
python3 -m tools.gen_dataset --split train --count "$COUNT" --workers "$cores" --input-hw "$HW" --out "$DATA"
python3 -m tools.gen_dataset --split heldout --count 600 --workers "$cores" --input-hw "$HW" --out "$DATA"

left=$((DEADLINE_S - ($(date +%s) - started) - EVAL_RESERVE_S))
if [ "$left" -lt 60 ]; then
    echo "only ${left} s left for training after rendering: lower COUNT or raise DEADLINE_S" >&2
    exit 3
fi
minutes=$(python3 -c "print(round($left / 60, 2))")
python3 -m tools.train_detector --device "$DEVICE" --data "$DATA" --minutes "$minutes" "${init_args[@]}" \
    --widths "$WIDTHS" --batch "$BATCH" --lr "$LR" --crop-batch "$CROP_BATCH" "${train_args[@]}" \
    --out "$OUT/run.pt" 2>&1 | tee "$OUT/train.log"
python3 -m tools.eval_detector --checkpoint "$OUT/run.pt" --data "$DATA" 2>&1 | tee "$OUT/eval.log"
echo "total $(($(date +%s) - started)) s"
