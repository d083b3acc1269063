"""The mAP figures of the model card: VOC all-point AP, the image weights a bootstrap resample gives it, and
the bootstrap's intervals."""

from __future__ import annotations

import numpy as np
import pytest

from tools.detect_utils import average_precision, average_precision_of, bootstrap_means, match_class

pytestmark = pytest.mark.integration

BOX_A, BOX_B = (10.0, 10.0, 50.0, 50.0), (100.0, 100.0, 140.0, 160.0)


def dets(*rows: tuple) -> np.ndarray:
    """rows of (x1, y1, x2, y2, score, class)."""
    return np.array(rows, np.float32).reshape(-1, 6)


def gts(*rows: tuple) -> np.ndarray:
    """rows of (class, x1, y1, x2, y2)."""
    return np.array(rows, np.float32).reshape(-1, 5)


def two_images() -> tuple[list[np.ndarray], list[np.ndarray]]:
    """One truth per image; a hit at 0.9 in the first, a background box at 0.8 then a hit at 0.7 in the second."""
    detections = [dets((*BOX_A, 0.9, 0)), dets((300, 300, 340, 340, 0.8, 0), (*BOX_B, 0.7, 0))]
    return detections, [gts((0, *BOX_A)), gts((0, *BOX_B))]


def test_ap_is_the_area_under_the_interpolated_precision_recall_curve() -> None:
    detections, truths = two_images()
    # recall 0.5 at precision 1, then recall 1 at precision 2/3
    assert average_precision(detections, truths, 0) == pytest.approx(0.5 * 1 + 0.5 * 2 / 3)


def test_a_second_box_on_a_found_truth_and_a_loose_box_are_false_positives() -> None:
    shifted = (BOX_A[0] + 25, BOX_A[1], BOX_A[2] + 25, BOX_A[3])  # IoU 15/65 with BOX_A
    detections = [dets((*BOX_A, 0.9, 0), (*BOX_A, 0.8, 0), (*shifted, 0.85, 0))]
    matches = match_class(detections, [gts((0, *BOX_A))], 0)
    np.testing.assert_array_equal(matches.hits, [True, False, False])
    np.testing.assert_allclose(matches.scores, [0.9, 0.85, 0.8], rtol=1e-6)
    assert average_precision(detections, [gts((0, *BOX_A))], 0) == pytest.approx(1.0)  # found first
    assert average_precision([dets((*shifted, 0.9, 0))], [gts((0, *BOX_A))], 0) == 0.0


def test_a_duplicate_of_a_found_truth_is_a_miss_even_where_it_also_overlaps_a_free_one() -> None:
    # VOC's rule: a detection goes to the truth it overlaps most; taken already, it is a false positive.
    truth_a, truth_b = (0.0, 0.0, 100.0, 100.0), (10.0, 0.0, 110.0, 100.0)  # IoU 0.82 with each other
    first, duplicate = (0.0, 0.0, 100.0, 100.0), (3.0, 0.0, 103.0, 100.0)  # IoU 0.94 with A, 0.87 with B
    matches = match_class([dets((*first, 0.9, 0), (*duplicate, 0.8, 0))], [gts((0, *truth_a), (0, *truth_b))], 0)
    np.testing.assert_array_equal(matches.hits, [True, False])


def test_other_classes_and_missing_truths() -> None:
    detections, truths = two_images()
    assert np.isnan(average_precision(detections, truths, 1))  # no truth of class 1
    one_missed = [dets((*BOX_A, 0.9, 0)), dets()]
    assert average_precision(one_missed, truths, 0) == pytest.approx(0.5)


def test_image_weights_count_an_image_that_many_times() -> None:
    detections, truths = two_images()
    matches = match_class(detections, truths, 0)
    assert average_precision_of(matches, np.array([2.0, 0.0])) == pytest.approx(1.0)
    assert average_precision_of(matches, np.array([0.0, 1.0])) == pytest.approx(0.5)
    assert np.isnan(average_precision_of(matches, np.zeros(2)))


def random_set(rng: np.random.Generator, images: int) -> tuple[list[np.ndarray], list[np.ndarray]]:
    detections, truths = [], []
    for _ in range(images):
        corner = rng.uniform(0, 200, (int(rng.integers(0, 4)), 2))
        truth = np.concatenate([corner, corner + rng.uniform(10, 40, corner.shape)], axis=1)
        near = truth + rng.normal(0, 4, truth.shape)  # most of them hits, some loose
        far = rng.uniform(0, 200, (int(rng.integers(0, 3)), 2))
        boxes = np.concatenate([near, np.concatenate([far, far + 20], axis=1)])
        detections.append(np.column_stack([boxes, rng.uniform(0, 1, len(boxes)), rng.integers(0, 2, len(boxes))]))
        truths.append(np.column_stack([rng.integers(0, 2, len(truth)), truth]))
    return detections, truths


def test_weights_give_the_ap_of_the_set_with_each_image_repeated() -> None:
    rng = np.random.default_rng(4)
    detections, truths = random_set(rng, 12)
    for _ in range(20):
        weights = rng.integers(0, 4, len(truths))
        repeated = [i for i, w in enumerate(weights) for _ in range(w)]
        for c in (0, 1):
            expected = average_precision([detections[i] for i in repeated], [truths[i] for i in repeated], c)
            got = average_precision_of(match_class(detections, truths, c), weights.astype(float))
            assert got == pytest.approx(expected, nan_ok=True)


def test_bootstrap_spreads_around_the_figure_and_is_seeded() -> None:
    detections, truths = random_set(np.random.default_rng(5), 60)
    matches = [match_class(detections, truths, c) for c in (0, 1)]
    point = float(np.mean([average_precision_of(m) for m in matches]))
    rounds = bootstrap_means(matches, 400, seed=1)
    low, high = np.percentile(rounds, [2.5, 97.5])
    assert low < point < high and high - low > 0.01
    np.testing.assert_array_equal(bootstrap_means(matches, 50, seed=1), rounds[:50])  # seeded


def test_two_models_are_resampled_alike_so_their_rounds_pair_up() -> None:
    """Round r of either model weights the images by the same draw: the paired difference the report prints."""
    detections, truths = random_set(np.random.default_rng(7), 30)
    fewer = [d[d[:, 4] > 0.5] for d in detections]
    a = [match_class(detections, truths, c) for c in (0, 1)]
    b = [match_class(fewer, truths, c) for c in (0, 1)]
    rng = np.random.default_rng(3)
    for got_a, got_b in zip(bootstrap_means(a, 5, seed=3), bootstrap_means(b, 5, seed=3), strict=True):
        weights = np.bincount(rng.integers(0, 30, 30), minlength=30).astype(float)
        assert got_a == pytest.approx(np.nanmean([average_precision_of(m, weights) for m in a]))
        assert got_b == pytest.approx(np.nanmean([average_precision_of(m, weights) for m in b]))


def test_the_report_prints_the_interval_and_the_paired_difference(capsys: pytest.CaptureFixture[str]) -> None:
    from tools.eval_detector import report

    detections, truths = random_set(np.random.default_rng(6), 40)
    worse = [d[d[:, 4] > 0.5] for d in detections]  # fewer boxes: lower recall, so a lower AP
    aps = report("set", worse, truths, rounds=200, baseline=detections)
    out = capsys.readouterr().out
    assert set(aps) == {"body", "solar_panel"}  # the classes random_set draws; the others have no truth
    base = np.mean([average_precision(detections, truths, c) for c in (0, 1)])
    mean = np.mean(list(aps.values()))
    assert mean < base
    assert f"mAP@0.5 {mean:.3f} over 2 classes, 40 images (95 % over 200 image resamples: " in out
    assert f"against the baseline's mAP@0.5 {base:.3f}: {mean - base:+.3f} (95 %, paired" in out


def test_a_negative_bootstrap_count_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    from tools.eval_detector import main

    with pytest.raises(SystemExit) as exit_info:
        main(["--bootstrap", "-5", "--skip-heldout", "--skip-campaign"])
    assert exit_info.value.code == 2
    assert "Expected --bootstrap >= 0" in capsys.readouterr().err
