"""Average the weights of checkpoints of one network (a "model soup"): the model card's weight averages.

    python -m tools.average_checkpoints --out /tmp/soup.pt tools/checkpoints/marvin_det_run8.pt /tmp/ds864/run9.pt

Float tensors (weights, batch-norm statistics) are averaged; integer ones (batch-norm step counts) are the
first checkpoint's. The meta (anchors, input size, widths) is the first checkpoint's, with `averaged_from`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch


def average(paths: list[Path]) -> dict:
    states = [torch.load(p, map_location="cpu", weights_only=False) for p in paths]
    first = states[0]
    for path, state in zip(paths[1:], states[1:], strict=True):
        if state["state_dict"].keys() != first["state_dict"].keys() or any(
            state["state_dict"][k].shape != v.shape for k, v in first["state_dict"].items()
        ):
            raise ValueError(f"Expected checkpoints of one network, but {path} differs from {paths[0]}")
    weights = {
        name: torch.stack([s["state_dict"][name] for s in states]).mean(0) if value.is_floating_point() else value
        for name, value in first["state_dict"].items()
    }
    return {"state_dict": weights, "meta": {**first["meta"], "averaged_from": [str(p) for p in paths]}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("checkpoints", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    if len(args.checkpoints) < 2:
        parser.error("Expected two or more checkpoints to average")
    try:
        soup = average(args.checkpoints)
    except ValueError as exc:
        parser.error(str(exc))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    torch.save(soup, args.out)
    print(f"wrote {args.out}: the mean of {len(args.checkpoints)} checkpoints")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
