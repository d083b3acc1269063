"""The campaign's wall time on this machine: every Table 2 test through the full stack (four service
processes, real UDP and NatNet, rendered frames, the detector), against the same missions flown in
real time (their simulated duration: the baseline a lab would spend), and the 10-minute budget.

    .venv/bin/python bench/campaign.py [--tests 1,2,...] [--rate 4]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sim.campaign.runner import run_test
from sim.campaign.scenarios import TABLE_2, scenario_for
from sim.campaign.service_plan import CampaignOptions

BUDGET_S = 600.0


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--tests", default=",".join(str(s.test) for s in TABLE_2))
    parser.add_argument("--rate", type=float, default=4.0)
    args = parser.parse_args()
    numbers = [int(t) for t in args.tests.split(",")]
    started = time.monotonic()
    simulated = 0.0
    print(f"{'test':>4} {'sim s':>7} {'wall s':>7} {'speed-up':>9}  outcome")
    with tempfile.TemporaryDirectory() as out:
        for number in numbers:
            result = run_test(scenario_for(number), CampaignOptions(out_dir=Path(out), rate=args.rate, record=False))
            simulated += result.sim_duration_s
            outcome = " ".join(d.outcome for d in result.drones)
            speed = result.sim_duration_s / result.wall_s if result.wall_s else 0.0
            print(f"{number:>4} {result.sim_duration_s:>7.1f} {result.wall_s:>7.1f} {speed:>8.1f}x  {outcome}")
    wall = time.monotonic() - started
    print(
        f"campaign: {wall:.0f} s wall for {simulated:.0f} s of missions (real time, the baseline): "
        f"{simulated / wall:.1f}x; budget {BUDGET_S:.0f} s -> {'met' if wall < BUDGET_S else 'MISSED'}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
