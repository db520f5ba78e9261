"""GPU out-of-memory: the batch is halved and retried down to 1, then the unit fails."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from pipeline.engine import BatchOOMError, run_batched, run_units
from pipeline.engine.batching import ENV_SIMULATE, SimulatedOOM, is_oom, simulate_oom_above


def _square(x: np.ndarray, sizes: list[int]):
    def fn(i0: int, i1: int) -> np.ndarray:
        sizes.append(i1 - i0)
        return x[i0:i1] ** 2

    return fn


def test_halves_on_simulated_oom_and_keeps_results():
    x = np.arange(10.0)
    sizes: list[int] = []
    with simulate_oom_above(3):
        out = run_batched(_square(x, sizes), len(x), 8, "squares")
    np.testing.assert_array_equal(np.concatenate(out), x ** 2)
    # 8 and 4 failed before fn ran; 2 fits and is kept for the rest
    assert sizes == [2, 2, 2, 2, 2]


def test_halves_on_torch_out_of_memory_error():
    x = np.arange(7.0)
    sizes: list[int] = []

    def fn(i0: int, i1: int) -> np.ndarray:
        sizes.append(i1 - i0)
        if i1 - i0 > 2:
            raise torch.cuda.OutOfMemoryError("CUDA out of memory. Tried to allocate 2 GiB")
        return x[i0:i1] + 1

    out = run_batched(fn, len(x), 16, "plus one")
    np.testing.assert_array_equal(np.concatenate(out), x + 1)
    assert sizes == [7, 3, 1, 1, 1, 1, 1, 1, 1]  # 7 -> 3 -> 1 (halving floors), then kept at 1
    assert is_oom(torch.OutOfMemoryError("x")) and is_oom(SimulatedOOM("x"))
    assert not is_oom(RuntimeError("shape mismatch"))


def test_oom_at_batch_one_fails_the_unit_with_a_clear_message():
    def work(key: str) -> None:
        with simulate_oom_above(0):
            run_batched(lambda a, b: None, 5, 4, f"descriptor over proposals of {key}")

    rep = run_units("match", ["scene_000001"], work, progress=False)
    f = rep.failed[0]
    assert f.error == "BatchOOMError"
    assert "descriptor over proposals of scene_000001" in f.message
    assert "even at batch size 1" in f.message and "[4, 2, 1]" in f.message


def test_other_errors_are_not_retried():
    calls: list[int] = []

    def fn(i0: int, i1: int):
        calls.append(i1 - i0)
        raise ValueError("bad input")

    with pytest.raises(ValueError, match="bad input"):
        run_batched(fn, 4, 4)
    assert calls == [4]


def test_environment_variable_simulates_oom(monkeypatch):
    monkeypatch.setenv(ENV_SIMULATE, "1")
    sizes: list[int] = []
    run_batched(_square(np.arange(3.0), sizes), 3, 3)
    assert sizes == [1, 1, 1]
    monkeypatch.setenv(ENV_SIMULATE, "x")
    with pytest.raises(ValueError, match=ENV_SIMULATE):
        run_batched(_square(np.arange(3.0), []), 3, 3)
    with pytest.raises(BatchOOMError), simulate_oom_above(0):
        run_batched(_square(np.arange(3.0), []), 3, 3)
