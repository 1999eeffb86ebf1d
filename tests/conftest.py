"""Shared fixtures: tiny grid helpers and the ../shared folder beside the clone."""

import os
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("SAFENAV_SHARED_DIR", REPO.parent / "shared"))
MOVINGAI = SHARED / "movingai"


@pytest.fixture(scope="session")
def movingai_dir():
    """The Moving AI benchmark subset in ../shared, or skip with the reason."""
    if not (MOVINGAI / "SOURCE.md").is_file():
        pytest.skip(f"Moving AI benchmark maps not found at {MOVINGAI} "
                    "(they live in ../shared beside the repository; CI has them)")
    return MOVINGAI


def grid_from_text(text):
    """A grid from rows of characters: '#' obstacle, '.' free, 'S' start, 'G' goal, 'v' virtual."""
    import safenav as sn

    table = {"#": 1, ".": 0, "S": -1, "G": -2, "v": 2}
    rows = [line.strip() for line in text.strip().splitlines()]
    return sn.Grid.from_codes(np.array([[table[ch] for ch in row] for row in rows]))
