"""Decision 0011: the README's Monte Carlo figures are on reporting seeds, the tests' runs on tuning seeds."""

from __future__ import annotations

import re
from pathlib import Path

from sim.campaign.montecarlo import REPORTING_SEEDS, TUNING_SEEDS

ROOT = Path(__file__).resolve().parents[2]
SEED = re.compile(r"--seed[\s\"',]+(\d+)")


def seeds_in(text: str) -> list[int]:
    return [int(s) for s in SEED.findall(text)]


def test_the_two_seed_ranges_are_disjoint() -> None:
    assert not set(TUNING_SEEDS) & set(REPORTING_SEEDS)


def test_every_readme_monte_carlo_row_names_reporting_seeds_only() -> None:
    pages = [ROOT / "README.md", ROOT / "docs" / "results.md"]
    rows = [line for page in pages for line in page.read_text().splitlines() if line.startswith("| Monte Carlo")]
    assert rows
    for row in rows:
        command = row.split("|")[2]
        # A row without --seed runs the default seed 0, a tuning seed.
        assert seeds_in(command), row
        assert all(seed in REPORTING_SEEDS for seed in seeds_in(command)), row


def test_the_tests_monte_carlo_runs_use_tuning_seeds_only() -> None:
    found = []
    for path in sorted((ROOT / "tests").rglob("*.py")):
        if path == Path(__file__).resolve():
            continue  # this file quotes the README's reporting seeds to test the pattern
        for line in path.read_text().splitlines():
            if "--monte-carlo" in line:
                found += [(path.name, seed) for seed in seeds_in(line)]
    assert found
    assert all(seed in TUNING_SEEDS for _, seed in found), found


def test_the_seed_pattern_reads_both_a_command_line_and_an_argument_list() -> None:
    assert seeds_in("`marvin campaign --monte-carlo 500 --seed 1000`, and `--seed 1001`") == [1000, 1001]
    assert seeds_in('main(["campaign", "--monte-carlo", "6", "--seed", "4"])') == [4]
