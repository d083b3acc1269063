"""The shipped mock-up file is the simulated lab's mock-up, part for part; a lab's file is checked on load."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from services.vision.mockup import PAPER_MOCKUP, MockupPart, load_mockup
from sim.world import SECOND_MOCKUP, MockupGeometry


@pytest.mark.parametrize(
    ("path", "geometry"),
    [(PAPER_MOCKUP, MockupGeometry()), (PAPER_MOCKUP.with_name("second.toml"), SECOND_MOCKUP)],
    ids=["paper", "second"],
)
def test_the_shipped_mockup_is_the_simulated_worlds(path: Path, geometry: MockupGeometry) -> None:
    shipped = load_mockup(path)
    world = geometry.parts()
    assert len(shipped.parts) == len(world)
    for mine, theirs in zip(shipped.parts, world, strict=True):
        assert mine.part == theirs.part
        assert mine.shape == "box"
        np.testing.assert_allclose(mine.center_m, theirs.center_m, atol=1e-9)
        np.testing.assert_allclose(mine.half_extents(), theirs.half_extents_m, atol=1e-9)


def test_a_file_with_a_wrong_part_names_it(tmp_path: Path) -> None:
    path = tmp_path / "m.toml"
    path.write_text('name = "x"\n[[parts]]\nname = "dish"\npart = "dish"\ncenter_m = [0, 0, 0]\nsize_m = [1, 1, 1]\n')
    with pytest.raises(ValueError, match="part"):
        load_mockup(path)
    path.write_text('name = "x"\n[[parts]]\nname = "can"\npart = "body"\nshape = "cylinder"\ncenter_m = [0, 0, 0]\n')
    with pytest.raises(ValueError, match="radius_m"):
        load_mockup(path)


def test_a_cylinders_rays_meet_it_where_its_surface_is() -> None:
    can = MockupPart(
        name="can", part="body", shape="cylinder", center_m=(0, 0, 0), radius_m=0.2, length_m=0.6, axis="x"
    )
    at_3m = np.eye(4)
    at_3m[:3, :3] = can.rotation()  # its axis along the camera's x
    at_3m[2, 3] = 3.0  # its centre 3 m down the optical axis
    rays = np.array([[0.0, 0.0, 1.0], [0.2 / 3.0 * 0.999, 0.0, 1.0], [0.0, 0.15 / 2.9, 1.0], [0.5, 0.0, 1.0]])
    depth = can.entry_depth(rays, at_3m)
    assert depth[0] == pytest.approx(2.8)  # the near side of the round surface
    assert depth[1] == pytest.approx(2.8, abs=1e-6)  # along the axis the surface is flat
    assert 2.8 < depth[2] < 2.95  # round, off the top
    assert depth[3] == np.inf  # beyond its end cap
