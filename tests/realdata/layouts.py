"""Few-image dataset folders laid out as the BOP site distributes HOT3D, HOPEv2 and HANDAL.

The pixels and GT come from the built-in generator at its ``tiny`` size (``pipeline.synth``,
ray-cast, so masks and images agree); everything else is the real downloads' layout, which
the generator does not write:

- HOT3D: ``train_quest3/000007`` + ``train_aria/001849`` (GT: the training clips) and
  ``test_quest3/001288`` + ``test_aria/003365`` (no GT, ``test_targets_bop24.json`` listing
  them), no ``test/`` folder (the toolkit's merged name); per-modality files, jpg, FISHEYE624
  (Quest3 16 parameters in ``gray1``, Aria 15 in ``rgb`` *and* a ``gray1`` stream beside it),
  no depth; onboarding ``object_ref_quest3_static/obj_XXXXXX_{up,down}`` in ``gray1`` without
  any mask folder (the Quest3 download ships none).
- HOPEv2: ``val/000003`` (GT, depth, no targets file) and ``test/000012`` (no GT, no depth),
  png; ``onboarding_static`` with masks.
- HANDAL: ``val/000002`` (GT) and ``test/000011`` (no GT, no depth), jpg;
  ``onboarding_static``.

A classic BOP19 dataset (``classic_layout``): T-LESS's names, ``test_primesense/000001..2``
with GT, CAD meshes in ``models_cad/``, ``test_targets_bop19.json``, no onboarding at all.

Built-only files (``objects.json``, ``.complete.json``, ``summary/``) are removed, and so is
every ``scene_gt_coco*`` file of the test splits.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
from omegaconf import OmegaConf

from pipeline.bop import io

REPO = Path(__file__).resolve().parents[2]
DATASETS = ("hot3d", "hopev2", "handal")

# real name -> (synth flavour, {synth scene: (gt split folder, id)}, {synth scene: (test
# split folder, id)})
LAYOUT = {
    "hot3d": ("synth_hot3d", {1288: ("train_quest3", 7), 3365: ("train_aria", 1849)},
              {1288: ("test_quest3", 1288), 3365: ("test_aria", 3365)}),
    "hopev2": ("synth_hopev2", {1: ("val", 3)}, {2: ("test", 12)}),
    "handal": ("synth_handal", {1: ("val", 2)}, {2: ("test", 11)}),
}
GT_SPLIT = {"hot3d": "train", "hopev2": "val", "handal": "val"}


def _build_synth(flavour: str, base: Path) -> Path:
    from pipeline.synth.generate import build_dataset
    from tests.synth_files import synth_dataset_file

    cfg = OmegaConf.create({"dataset": synth_dataset_file(flavour, base)})
    cfg.dataset.synth.size = "tiny"
    cfg.dataset.synth.workers = 1
    OmegaConf.resolve(cfg)
    rep = build_dataset(cfg.dataset.synth, cfg.dataset.root, fail_fast=True, progress=False)
    assert rep.ok, rep
    return Path(cfg.dataset.root)


def _strip_gt(scene: Path) -> None:
    """A test scene as downloaded: no scene_gt*, no masks, no COCO GT, no depth."""
    for p in list(scene.iterdir()):
        n = p.name
        if n.startswith(("scene_gt", "mask", "depth")):
            shutil.rmtree(p) if p.is_dir() else p.unlink()


def _add_aria_gray1(scene: Path) -> None:
    """Aria scenes ship gray1 / gray2 streams beside rgb: a gray1 copy of the rgb stream."""
    cams = json.loads((scene / "scene_camera_rgb.json").read_text())
    (scene / "gray1").mkdir()
    for p in sorted((scene / "rgb").iterdir()):
        img = io.read_image(p)
        io.write_image(scene / "gray1" / p.name, cv2.cvtColor(img, cv2.COLOR_RGB2GRAY))
    (scene / "scene_camera_gray1.json").write_text(json.dumps(cams))
    for stem in ("scene_gt", "scene_gt_info"):
        if (scene / f"{stem}_rgb.json").is_file():
            shutil.copy(scene / f"{stem}_rgb.json", scene / f"{stem}_gray1.json")


def build_real_layout(name: str, base: Path) -> Path:
    """``base/<name>/`` in the real download's layout (module docstring); returns it."""
    flavour, gt_scenes, test_scenes = LAYOUT[name]
    src = _build_synth(flavour, base / "synth")
    root = base / name
    (root / "models").mkdir(parents=True)
    for p in (src / "models").iterdir():
        shutil.copy(p, root / "models" / p.name)
    for sid, (folder, new_id) in gt_scenes.items():
        shutil.copytree(src / "test" / f"{sid:06d}", root / folder / f"{new_id:06d}")
    targets = []
    for sid, (folder, new_id) in test_scenes.items():
        d = root / folder / f"{new_id:06d}"
        shutil.copytree(src / "test" / f"{sid:06d}", d)
        _strip_gt(d)
        targets += [{"scene_id": new_id, "im_id": t["im_id"]}
                    for t in io.load_targets(src / "test_targets_bop24.json")
                    if t["scene_id"] == sid]
    io.save_targets(root / "test_targets_bop24.json", targets)
    onb = "object_ref_quest3_static" if name == "hot3d" else "onboarding_static"
    shutil.copytree(src / "onboarding_static", root / onb)
    if name == "hot3d":
        for folder, new_id in list(gt_scenes.values()) + list(test_scenes.values()):
            if folder.endswith("_aria"):
                _add_aria_gray1(root / folder / f"{new_id:06d}")
        for seq in (root / onb).iterdir():  # Quest3 onboarding: no masks
            for p in list(seq.iterdir()):
                if p.name.startswith("mask"):
                    shutil.rmtree(p)
    return root


def classic_layout(base: Path) -> Path:
    """``base/tless/`` as T-LESS unpacks (module docstring), pixels from ``synth_hopev2``."""
    src = _build_synth("synth_hopev2", base / "synth")
    root = base / "tless"
    shutil.copytree(src / "models", root / "models_cad")
    shutil.copytree(src / "test", root / "test_primesense")
    for d in (root / "test_primesense").iterdir():
        for p in d.glob("scene_gt_coco*"):
            p.unlink()
    shutil.copy(src / "test_targets_bop19.json", root / "test_targets_bop19.json")
    return root
