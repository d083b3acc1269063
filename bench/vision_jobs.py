"""How many inferences to run at once: one per stream, one more fixed, or governed (the default),
alternating in rounds so the machine's drift falls on every policy alike.

    .venv/bin/python bench/vision_jobs.py [--rates 60,45] [--rounds 4] [--frames 900] [--model PATH]

Each run is bench/vision.py's paced loop: a camera delivers frame i at i / rate, the loop takes the newest
frame once a slot is free, and latency runs from that frame's capture to its publish. Prints each run's
p50 / p99 frame-to-publish, the share of inferences that ran beside another, the governor's trips and the
run's median inference that ran alone over the frame period, then each policy's mean p99 per rate.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import uuid
from pathlib import Path

import numpy as np
import openvino as ov

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from vision import make_frames, resolve_model, run_async

from schemas.vision import TargetObservation
from services.common.config import RuntimeConfig
from services.common.service import ServiceContext
from services.vision.detector import CompiledDetector, load_model
from services.vision.localise import DepthPolicy, Extrinsics
from services.vision.pipeline import Pipeline
from services.vision.service import ObservationSink
from services.vision.settings import OvSettings


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model")
    parser.add_argument("--rates", default="60,45", help="camera rates in Hz, comma-separated")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--frames", type=int, default=900)
    args = parser.parse_args()
    rates = [float(rate) for rate in args.rates.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        model_path, origin = resolve_model(args.model, 320, Path(tmp))
        core = ov.Core()
        detector = CompiledDetector(core, load_model(core, model_path), OvSettings(precision="f32"))
        pipeline = Pipeline(detector, DepthPolicy(), Extrinsics.identity())
        frames, frames_origin = make_frames(args.frames)
        print(f"model: {model_path.name} ({origin}); frames: {frames_origin}; {args.frames} frames a run")
        streams = int(detector.runtime_properties((848, 480))["NUM_STREAMS"])
        policies = {f"{streams} running": streams, f"{streams + 1} running": streams + 1, "governed": 0}
        p99: dict[tuple[float, str], list[float]] = {}
        with ServiceContext.open("vision", RuntimeConfig(lab=f"bench{uuid.uuid4().hex[:6]}")) as ctx:
            publisher = ctx.bus.publisher(ctx.keys.observation("cam0"), TargetObservation)
            sink = ObservationSink(publisher, ctx.clock, ctx.health)
            for round_no in range(args.rounds):
                for rate in rates:
                    cells = []
                    for name, jobs in policies.items():
                        result = run_async(pipeline, frames, args.frames, sink, jobs, rate)
                        p99.setdefault((rate, name), []).append(result["p99_ms"])
                        cells.append(
                            f"{name}: p50 {result['p50_ms']:5.1f} p99 {result['p99_ms']:5.1f} "
                            f"beside {result['beside_pct']:3.0f} % trips {result['trips']:.0f} "
                            f"alone/period {result['alone_inference_ms'] * rate / 1000:.2f}"
                        )
                    print(f"round {round_no} {rate:3.0f} Hz | " + " | ".join(cells), flush=True)
    for rate in rates:
        means = ", ".join(f"{name} {np.mean(p99[(rate, name)]):.1f}" for name in policies)
        print(f"{rate:3.0f} Hz, mean p99 frame-to-publish over {args.rounds} rounds (ms): {means}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
