"""pipeline.config.settings: a config read as plain data, with DictConfig's attribute reads and
its errors."""

import copy
import pickle

import pytest
from omegaconf import OmegaConf
from omegaconf.errors import ConfigAttributeError

from pipeline.config import Settings, load_config, settings


def test_settings_read_as_the_config_reads():
    cfg = load_config([])
    s = settings(cfg.onboard_masks)
    assert s == OmegaConf.to_container(cfg.onboard_masks, resolve=True)
    assert s.grabcut.boundary.max_side == cfg.onboard_masks.grabcut.boundary.max_side
    assert isinstance(s.grabcut, Settings) and isinstance(s.grabcut.shadow_factors, list)
    assert isinstance(s.retry[0], Settings) and s.retry[0].seed.miss_frac == 0.25
    # resolved: no interpolation left behind
    d = settings(OmegaConf.create({"a": 2, "b": "${a}", "c": [{"d": "${a}"}]}))
    assert d.b == 2 and d.c[0].d == 2


def test_a_missing_setting_names_its_dotted_path():
    s = settings(load_config([]).onboard_masks)
    with pytest.raises(ConfigAttributeError, match=r"onboard_masks\.footprint\.nope"):
        _ = s.footprint.nope
    with pytest.raises(ConfigAttributeError, match=r"onboard_masks\.hull\.nope"):
        _ = settings({**s.hull, "miss_frac": 0.5}, s.hull._path).nope
    with pytest.raises(ConfigAttributeError, match=r"full_key: x\.nope"):
        _ = settings(OmegaConf.create({"x": {"y": 1}})).x.nope
    with pytest.raises(AttributeError):
        _ = s._nope  # (not a setting: copy and pickle ask for such names)


def test_settings_copy_and_pickle_with_their_paths():
    s = settings(load_config([]).onboard_masks)
    for t in (copy.deepcopy(s), pickle.loads(pickle.dumps(s))):
        assert t == s and isinstance(t.desk, Settings)
        with pytest.raises(ConfigAttributeError, match=r"onboard_masks\.desk\.nope"):
            _ = t.desk.nope
