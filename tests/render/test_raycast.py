"""Mesh ray casting: Embree against the NumPy reference, textures, PLY / GLB loading."""

from pathlib import Path

import cv2
import numpy as np
import pytest

from pipeline.bop.camera import Camera, Fisheye624
from pipeline.render.mesh import TexturedMesh, load_textured_mesh, sample_texture
from pipeline.render.raycast import (
    projected_box,
    render_meshes,
    render_meshes_reference,
    render_silhouette,
)
from pipeline.synth import procedural as proc

OBJECTS = Path(__file__).resolve().parents[2] / "assets" / "objects"


def _objects():
    rng = np.random.default_rng(0)
    tex = proc.object_texture(rng, proc.make_palette(rng), np.random.default_rng(1), 64)
    box = proc.make_object("box", {"size_mm": [60, 90, 140]}, tex, "box")
    can = proc.make_object("can", {"radius_mm": 40, "height_mm": 100}, tex, "can")
    R1 = cv2.Rodrigues(np.array([0.4, -0.3, 0.2]))[0]
    R2 = cv2.Rodrigues(np.array([-1.2, 0.5, 0.1]))[0]
    return [(box, R1, np.array([-30.0, 10.0, 600.0])), (can, R2, np.array([40.0, -5.0, 520.0]))]


CAMERAS = {
    "pinhole": Camera("pinhole", 180.0, 182.0, 31.7, 24.2, 64, 48),
    "equidistant": Camera("equidistant", 150.0, 150.0, 31.5, 23.5, 64, 48),
    "fisheye624": Fisheye624(150.0, 150.5, 31.5, 23.5, (0.03, -0.01, 0.002, 0, 0, 0),
                             (2e-4, -1e-4), (3e-4, 0, -2e-4, 1e-4), 64, 48),
}


@pytest.mark.parametrize("name", list(CAMERAS))
def test_embree_matches_reference(name):
    cam, items = CAMERAS[name], _objects()
    out = render_meshes(items, cam, return_amodal=True)
    depth_ref, inst_ref = render_meshes_reference(items, cam)
    same = out.instance == inst_ref
    # float32 BVH vs float64 reference: at most a few pixel rays grazing an edge may differ
    assert (~same).sum() <= 3, f"{(~same).sum()} pixels differ"
    both = same & (inst_ref >= 0)
    assert both.sum() > 300
    assert np.abs(out.depth[both] - depth_ref[both]).max() < 0.05  # mm
    assert np.all(out.depth[out.instance < 0] == 0)
    # each item's amodal mask is its render alone, and covers its visible pixels
    for k, it in enumerate(items):
        alone = render_meshes([it], cam)
        assert np.array_equal(out.amodal[k], alone.instance == 0)
        assert np.all(out.amodal[k][out.instance == k])


def test_silhouette_on_enlarged_canvas_matches_image_render():
    cam, items = CAMERAS["fisheye624"], _objects()
    mesh, R, t = items[0]
    full = render_meshes([items[0]], cam).instance == 0
    big = cam.enlarged(cam.width, cam.height)
    box = projected_box(mesh, R, t, big, pad_px=2)
    sil = render_silhouette(mesh, R, t, big, box)
    canvas = np.zeros((big.height, big.width), bool)
    canvas[box[1]:box[3], box[0]:box[2]] = sil
    inner = canvas[cam.height:2 * cam.height, cam.width:2 * cam.width]
    assert np.array_equal(inner, full)


def test_shading_and_background():
    cam = CAMERAS["pinhole"]
    v = np.array([[-500, -500, 0], [500, -500, 0], [500, 500, 0], [-500, 500, 0.0]])
    plane = TexturedMesh(v, [[0, 1, 2], [0, 2, 3]], vertex_colors=np.full((4, 3), 200))
    # plane facing the camera at 1 m, light along the view axis: fully lit
    light = {"direction": (0, 0, -1), "ambient": 0.2, "diffuse": 0.8}
    out = render_meshes([(plane, np.eye(3), np.array([0, 0, 1000.0]))], cam, light)
    assert np.all(out.rgb == 200) and np.allclose(out.depth, 1000.0, atol=1e-3)
    # grazing light: ambient only; light from behind the plane (two-sided shading) too
    light = {"direction": (0, 1, 0), "ambient": 0.5, "diffuse": 0.5}
    out = render_meshes([(plane, np.eye(3), np.array([0, 0, 1000.0]))], cam, light)
    assert np.all(np.abs(out.rgb.astype(int) - 100) <= 1)
    bg = render_meshes([(plane, np.eye(3), np.array([0, 0, -10.0]))], cam, None, (1, 2, 3))
    assert np.all(bg.rgb == [1, 2, 3]) and np.all(bg.instance == -1)


def test_sample_texture():
    tex = np.arange(4 * 6 * 3, dtype=np.uint8).reshape(4, 6, 3)
    i, j = np.mgrid[0:4, 0:6]
    uv = np.stack([(j.ravel() + 0.5) / 6, 1 - (i.ravel() + 0.5) / 4], 1)
    for f in ("bilinear", "nearest"):
        got = sample_texture(tex, uv, f)
        np.testing.assert_allclose(got * 255, tex.reshape(-1, 3), atol=1e-3)
    mid = sample_texture(tex, np.array([[1.0 / 6, 1 - 0.5 / 4]]))  # between texels 0 and 1
    np.testing.assert_allclose(mid[0] * 255, (tex[0, 0] + tex[0, 1]) / 2, atol=1e-3)


def test_ply_round_trip(tmp_path):
    mesh, _, _ = _objects()[1]
    p = mesh.save_ply(tmp_path / "obj_000001.ply")
    assert (tmp_path / "obj_000001.png").is_file()
    back = load_textured_mesh(p)
    np.testing.assert_allclose(back.vertices, mesh.vertices, atol=1e-3)
    np.testing.assert_array_equal(back.faces, mesh.faces)
    np.testing.assert_allclose(back.uv, mesh.uv, atol=1e-6)
    np.testing.assert_array_equal(back.texture, mesh.texture)
    vc = TexturedMesh(mesh.vertices, mesh.faces,
                      vertex_colors=np.tile([10, 200, 30], (len(mesh.vertices), 1)))
    back2 = load_textured_mesh(vc.save_ply(tmp_path / "vc.ply"))
    np.testing.assert_array_equal(back2.vertex_colors, vc.vertex_colors)
    assert p.read_bytes() == mesh.save_ply(tmp_path / "again.ply").read_bytes().replace(
        b"again.png", b"obj_000001.png")


def test_glb_loads_in_mm_with_texture():
    m = load_textured_mesh(OBJECTS / "hot3d" / "5462893327580.glb")
    ext = m.vertices.max(0) - m.vertices.min(0)
    assert 140 < ext.max() < 170 and ext.min() < 15  # a phone, in millimetres
    assert m.uv is not None and m.texture.ndim == 3


def test_missing_mesh_file(tmp_path):
    from pipeline.utils.files import FileFormatError

    with pytest.raises(FileFormatError, match="mesh file not found"):
        load_textured_mesh(tmp_path / "nope.glb")


def test_projected_box_bounds_long_edges_under_fisheye():
    """A 400 mm slab (two triangles per face) close to a wide fisheye: its edges bow outwards
    between the vertices, and the box must still hold the whole silhouette."""
    slab = proc.make_object("box", {"size_mm": [400, 120, 10]},
                            np.full((8, 8, 3), 128, np.uint8), "slab")
    cam = Camera("equidistant", 60.0, 60.0, 63.5, 63.5, 128, 128)
    R = cv2.Rodrigues(np.array([0.3, 0.2, 0.1]))[0]
    t = np.array([30.0, 120.0, 160.0])
    full = render_silhouette(slab, R, t, cam)
    x0, y0, x1, y1 = projected_box(slab, R, t, cam, pad_px=1)
    inside = np.zeros_like(full)
    inside[y0:y1, x0:x1] = True
    assert full.sum() > 500 and not np.any(full & ~inside)
    # the vertices alone would miss part of it: the outline points matter here
    uv, _ = cam.project(slab.vertices @ R.T + t)
    ys, xs = np.nonzero(full)
    assert xs.max() > uv[:, 0].max() + 1 or ys.max() > uv[:, 1].max() + 1 or \
        xs.min() < uv[:, 0].min() - 1 or ys.min() < uv[:, 1].min() - 1
