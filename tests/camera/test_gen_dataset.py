"""Dataset rendering: one scene per (split, index), letterboxed to whatever model input is asked for."""

from __future__ import annotations

import numpy as np
import pytest

from tools.gen_dataset import main, render_sample


@pytest.mark.parametrize("index", [0, 7])
def test_a_larger_input_is_the_same_scene_at_a_larger_scale(index: int) -> None:
    small, small_labels = render_sample("heldout", index, (256, 448))
    large, large_labels = render_sample("heldout", index, (384, 640))
    assert small.shape == (256, 448, 3) and large.shape == (384, 640, 3)
    assert len(large_labels) > 0 and large_labels[:, 0].tolist() == small_labels[:, 0].tolist()
    # every box grows by the one letterbox scale ratio (the labels follow the pixels, not a fixed size)
    sizes_small = small_labels[:, 3:5] - small_labels[:, 1:3]
    sizes_large = large_labels[:, 3:5] - large_labels[:, 1:3]
    ratio = sizes_large / sizes_small
    assert 1.3 < ratio.mean() < 1.6
    assert np.allclose(ratio, ratio.mean(), rtol=0.02)
    for image, labels in ((small, small_labels), (large, large_labels)):
        h, w = image.shape[:2]
        assert np.all(labels[:, 1:] >= 0) and np.all(labels[:, [1, 3]] <= w) and np.all(labels[:, [2, 4]] <= h)


def test_the_same_index_renders_the_same_image() -> None:
    first, first_labels = render_sample("train", 3, (256, 448))
    again, again_labels = render_sample("train", 3, (256, 448))
    assert np.array_equal(first, again) and np.array_equal(first_labels, again_labels)


@pytest.mark.parametrize("bad", ["384", "380,640", "384,640,3", "0,640"])
def test_an_input_size_that_is_not_two_multiples_of_32_is_refused(bad: str, tmp_path, capsys) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["--split", "heldout", "--count", "1", "--out", str(tmp_path), "--input-hw", bad])
    assert stop.value.code == 2 and "multiples of 32" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())
