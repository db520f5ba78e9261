"""Hydra config composition for stages, tests and notebooks.

Stages call ``load_config(overrides)`` (Hydra's compose API) rather than ``@hydra.main``, so
they change no working directory, create no log folders and tests compose the same configs
in-process: ``python -m stages.propose dataset=synth_hot3d segmentor=oracle``.

``build(node, what)`` makes a back-end from its config group: the ``_target_`` class called
with the other keys; the YAML holds every default, and a key the class does not take or needs
and lacks is a ``ConfigError`` naming group and key. Every numeric setting has its range in
``pipeline.ranges``, checked by ``load_config``, ``setting`` and ``build``.
"""

from __future__ import annotations

import inspect
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from hydra import compose, initialize_config_dir
from hydra.utils import get_class
from omegaconf import DictConfig, ListConfig, OmegaConf
from omegaconf.errors import ConfigAttributeError

from pipeline.ranges import problem, problems
from pipeline.utils.files import SetupError

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"


def synth_dataset_root(*, _root_) -> str:
    """``dataset.root`` of a built-in synthetic dataset (``root: ${synth_dataset_root:}``):
    ``pipeline.layout.DatasetPaths.synth_dataset`` of the config's outputs root, paths and dataset.

    The one owner of that path, which the DAG's deps name too; an experiment refuses another
    ``dataset.root`` for a synthetic dataset (its DVC deps would not follow).
    """
    from pipeline.layout import Layout

    return str(Layout.from_config(_root_).datasets.synth_dataset(str(_root_.dataset.name)))


OmegaConf.register_new_resolver("synth_dataset_root", synth_dataset_root, replace=True)


class ConfigError(SetupError, ValueError):
    """A config that cannot run: an option no group has, a setting outside its range, a group
    that cannot build its back-end (no ``_target_``, a key the class does not take, or one it
    needs that the group lacks); the message names the group and key."""


class MissingBackendPackage(SetupError, ImportError):
    """A back-end's package (segment-anything, timm, sam2, onnx2torch...) is missing."""


def load_config(overrides: Sequence[str] = (), config_name: str = "config") -> DictConfig:
    """Compose ``conf/<config_name>.yaml`` with Hydra overrides; interpolations resolved and
    every numeric setting checked against its range (``pipeline.ranges``).

    Raises:
        ConfigError: an option no group has (naming the group's options), an override Hydra
            cannot parse or apply, or a setting outside its range -- one line each.
    """
    from hydra.errors import HydraException, MissingConfigException
    from omegaconf.errors import OmegaConfBaseException

    try:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            cfg = compose(config_name=config_name, overrides=list(overrides))
        OmegaConf.resolve(cfg)
    except MissingConfigException as e:  # an option no group has (an OSError, too)
        missing = str(e.missing_cfg_file or "")
        group, _, option = missing.rpartition("/")
        if group and e.options is not None:
            raise ConfigError(f"{group}={option}: no option {missing} (conf/{missing}.yaml); "
                              f"the options of {group}: {', '.join(e.options)}") from None
        raise ConfigError(" ".join(str(e).split())) from None
    except (HydraException, OmegaConfBaseException) as e:  # an override it cannot apply
        raise ConfigError(f"{type(e).__name__}: {' '.join(str(e).split())}") from None
    check_ranges(OmegaConf.to_container(cfg, resolve=True))
    return cfg


class Settings(dict):
    """A resolved config subtree as plain nested dicts and lists, read by attribute as a
    ``DictConfig`` is (``s.grabcut.max_side``); ``settings`` makes one.

    For the loops that read their settings per frame or per voxel block: a ``DictConfig``
    attribute read costs about 16 us (validation, interpolation, node wrapping), a dict's under
    1 us; the onboarding-mask bench made 124k such reads (about 2 of its 280 CPU s; cProfile
    made them look like 17). A key it lacks is a ``ConfigAttributeError`` naming its dotted
    path, as a struct ``DictConfig``'s. (``OmegaConf.merge`` takes no dict subclass first:
    ``settings({**s, key: value})`` sets a key.)
    """

    __slots__ = ("_path",)

    def __init__(self, items: Mapping, path: str = "") -> None:
        super().__init__(items)
        self._path = path

    def __getattr__(self, key: str) -> Any:
        try:
            return self[key]
        except KeyError:
            if key.startswith("_"):  # (copy and pickle ask for __setstate__ and the like)
                raise AttributeError(key) from None
            raise ConfigAttributeError(f"Missing key {key}\n    full_key: {self._path}{key}"
                                       ) from None

    def __reduce__(self) -> tuple:
        return Settings, (dict(self), self._path)


def settings(node: Any, path: str = "") -> Any:
    """``node`` (a ``DictConfig``, ``ListConfig``, mapping or plain value; ``path``: its dotted
    key) with every interpolation resolved, its mappings ``Settings`` and its sequences lists."""
    if isinstance(node, (DictConfig, ListConfig)):
        full = node._get_full_key(None)
        path = path or (f"{full}." if full else "")
        node = OmegaConf.to_container(node, resolve=True)
    if isinstance(node, Settings):
        path = path or node._path
    if isinstance(node, Mapping):
        return Settings({str(k): settings(v, f"{path}{k}.") for k, v in node.items()}, path)
    if isinstance(node, (list, tuple)):
        return [settings(v, f"{path}{i}.") for i, v in enumerate(node)]
    return node


def check_ranges(node: Mapping, what: str = "") -> None:
    """Every numeric setting of ``node`` (plain data; ``what``: its group's path) inside its
    range (``pipeline.ranges``); else a ``ConfigError`` naming the first key outside it."""
    bad = problems(node, what)
    if bad:
        more = f" (and {len(bad) - 1} more: {'; '.join(bad[1:3])})" if len(bad) > 1 else ""
        raise ConfigError(bad[0] + more)


def build(node: Mapping, what: str, name: str = "name", pass_name: bool = False,
          **extra: Any) -> Any:
    """The back-end of config group ``what``: ``node._target_`` called with the node's other keys
    and ``extra`` (run-time arguments); ``name`` is passed on only with ``pass_name``.

    Called directly, not through Hydra, so the back-end's own errors reach the user unwrapped.
    Raises ConfigError (no ``_target_``, a setting outside its range, keys that do not fit the
    constructor) and MissingBackendPackage (the module needs a package not installed).
    """
    cls, kwargs, label = _backend(node, what, name, pass_name, extra)
    try:
        return cls(**kwargs)
    except MissingBackendPackage:
        raise
    except ImportError as e:  # a package the constructor imports is not installed
        raise _missing_package(label, e) from e


def check_backend(node: Mapping, what: str, name: str = "name", pass_name: bool = False,
                  **extra: Any) -> None:
    """What ``build`` checks, without building (no model loaded): the class resolves and imports,
    the keys fit its constructor, the numbers are in range; so a bad setting stops a stage before
    its folder is touched.
    """
    _backend(node, what, name, pass_name, extra)


def _backend(node: Mapping, what: str, name: str, pass_name: bool,
             extra: Mapping[str, Any]) -> tuple[Any, dict, str]:
    """``(class, keyword arguments, label)`` of a back-end's config group, checked."""
    d = OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) \
        else dict(node)
    if "_target_" not in d:
        raise ConfigError(f"config group `{what}` has no `_target_`: cannot build the back-end "
                          f"(keys: {sorted(d)})")
    label = f"{what}={d[name]}" if name in d else what  # (a group may have no name key)
    check_ranges({k: v for k, v in d.items() if k not in ("_target_", name)}, what)
    if not pass_name:
        d.pop(name, None)
    target = str(d.pop("_target_"))
    d.update(extra)
    try:
        cls = get_class(target)
    except ImportError as e:  # a package of the models extra is not installed
        raise _missing_package(label, e) from e
    try:
        inspect.signature(cls).bind(**d)
    except TypeError as e:
        raise ConfigError(f"{label} ({target}): {e} (the keys of the group are "
                          "the constructor's arguments)") from None
    return cls, d, label


def _missing_package(label: str, e: ImportError) -> MissingBackendPackage:
    return MissingBackendPackage(
        f"{label} needs the Python package {e.name or ''!r}, which is not installed "
        f"({e}): it comes with the project's 'models' extra: "
        f"pip install -e '.[models]' (make test's .venv-test has it)")


def setting(node: Mapping, what: str, key: str, kind: type) -> Any:
    """``kind(node[key])`` for the typed settings below a stage (built once, in its
    ``make_work``); a missing key, a value that is no ``kind`` or one outside the key's range
    (``pipeline.ranges``) is a ``ConfigError`` naming ``<what>.<key>`` and the value."""
    if key not in node:
        raise ConfigError(f"{what}.{key} is missing (conf/{what}/ has every key of the group)")
    raw = node[key]
    if isinstance(raw, (DictConfig, ListConfig)):
        raw = OmegaConf.to_container(raw, resolve=True)
    if (why := problem(f"{what}.{key}", raw)) is not None:
        raise ConfigError(why)
    try:
        return kind(node[key])
    except (TypeError, ValueError):
        raise ConfigError(f"{what}.{key}={node[key]!r}: expected a {kind.__name__}") from None
