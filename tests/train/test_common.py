import pytest

from lbc.profiles import TrainConfig
from lbc.train.common import lr_factor


def test_constant_schedule_keeps_the_base_rate():
    cfg = TrainConfig()
    assert [lr_factor(cfg, s, 100) for s in (0, 50, 99)] == [1.0, 1.0, 1.0]


def test_cosine_schedule_decays_from_one_to_the_floor():
    cfg = TrainConfig(lr_schedule="cosine", final_lr_fraction=0.02)
    factors = [lr_factor(cfg, s, 101) for s in range(101)]
    assert factors[0] == pytest.approx(1.0)
    assert factors[50] == pytest.approx(0.51)
    assert factors[-1] == pytest.approx(0.02)
    assert all(a >= b for a, b in zip(factors, factors[1:]))
    assert lr_factor(cfg, 500, 101) == pytest.approx(0.02)  # past the end (resumed longer run)
