"""tools/ holds scripts run from the repository root (`python -m tools.X`), not an installed package:
make it importable here too when pytest is started as a bare `pytest`."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = str(Path(__file__).resolve().parents[2])
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
