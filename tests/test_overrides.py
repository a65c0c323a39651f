"""``--set`` overrides: dotted keys through the nested configs, values parsed by type, one clear error otherwise."""

import pytest

from lbc.agents.control import CAMERA_CONTROLLER
from lbc.errors import LbcError
from lbc.overrides import apply_overrides, parse_set_items, valid_keys
from lbc.profiles import get_profile

CPU = get_profile("cpu")


def test_overrides_set_nested_fields_of_every_type_and_leave_the_rest():
    new = apply_overrides(CPU, parse_set_items(["distill.lr=5e-4", "collect.episodes=10", "dagger.iterations=2",
                                                 "privileged_net.up_channels=32,32,16", "collect.side_views=false",
                                                 "privileged.max_iters=none", "bev_crop_px=64"]))
    assert (new.distill.lr, new.collect.episodes, new.dagger.iterations) == (5e-4, 10, 2)
    assert new.privileged_net.up_channels == (32, 32, 16) and new.collect.side_views is False
    assert new.privileged.max_iters is None and new.bev_crop_px == 64
    assert new.distill.epochs == CPU.distill.epochs and new.camera == CPU.camera
    assert apply_overrides(CPU, {}) is CPU


def test_a_later_item_of_the_same_key_wins():
    assert parse_set_items(["distill.lr=1e-3", "distill.lr=2e-3"]) == {"distill.lr": "2e-3"}


def test_a_config_checks_its_overrides_together():
    # each alone breaks the creep check (creep_mps must exceed brake_below_mps); together they pass it
    cfg = apply_overrides(CAMERA_CONTROLLER, {"brake_below_mps": "3.0", "creep_mps": "4.0"}, "controller.")
    assert (cfg.brake_below_mps, cfg.creep_mps) == (3.0, 4.0)
    with pytest.raises(LbcError, match="creep_mps"):
        apply_overrides(CAMERA_CONTROLLER, {"brake_below_mps": "3.0"}, "controller.")


@pytest.mark.parametrize("item, message", [
    ("distill.lr", "--set wants KEY=VALUE (e.g. distill.lr=5e-4), got 'distill.lr'"),
    ("distill.lrr=1", "unknown --set key 'distill.lrr'; valid keys: distill.epochs, distill.batch_size, distill.lr,"),
    ("distil.lr=1", "unknown --set key 'distil.lr'; valid keys: name, bev_crop_px, camera.width_px,"),
    ("distill=1", "--set key 'distill' names a group; set one of its fields: distill.epochs,"),
    ("distill.lr=fast", "--set distill.lr wants a number, got 'fast'"),
    ("dagger.iterations=2.5", "--set dagger.iterations wants an integer, got '2.5'"),
    ("collect.side_views=maybe", "--set collect.side_views wants true or false, got 'maybe'"),
    ("recover.agent_s=2", "--set recover.agent_s wants 2 comma-separated values, got '2'"),
    ("distill.lr.x=1", "unknown --set key 'distill.lr.x'"),
])
def test_a_wrong_key_or_value_is_one_clear_error(item, message):
    with pytest.raises(LbcError) as err:
        apply_overrides(CPU, parse_set_items([item]))
    assert str(err.value).startswith(message)


def test_per_command_entries_are_keys_and_their_errors_name_the_entries():
    cfg = apply_overrides(CAMERA_CONTROLLER, {"lateral.2.kp": "1.4", "waypoint_index.1": "2"}, "controller.")
    assert cfg.lateral[2].kp == 1.4 and cfg.waypoint_index[1] == 2 and cfg.lateral[1] == CAMERA_CONTROLLER.lateral[1]
    with pytest.raises(LbcError, match=r"needs one of the entries \[1, 2, 3, 4\] after 'controller.lateral'"):
        apply_overrides(CAMERA_CONTROLLER, {"lateral.7.kp": "1"}, "controller.")
    assert "controller.lateral.2.kp" in valid_keys(CAMERA_CONTROLLER, "controller.")
