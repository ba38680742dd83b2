"""Catalog queries and srp_render with numpy outputs."""
import numpy as np
import pytest

import srp


def test_tableware(catalog):
    assert len(catalog) == 7
    names = [o.name for o in catalog.objects()]
    assert names == ["tray", "plate", "bowl", "mug", "cup", "can", "box"]
    i = catalog.find(4)
    info = catalog.object_info(i)
    assert info.id == 4 and info.name == "mug" and info.num_triangles > 0
    assert info.bbox_max[2] > info.bbox_min[2]
    g = catalog.grasp(i, 0)
    assert g.shape == (7,) and abs(np.linalg.norm(g[3:]) - 1) < 1e-9
    tray = catalog.object_info(catalog.find(1))
    assert tray.support == srp.SRP_SUPPORT_IN and tray.num_symmetries >= 1
    assert catalog.symmetry(catalog.find(1), 0).shape == (7,)


def test_catalog_errors(catalog):
    with pytest.raises(srp.NotFoundError):
        catalog.find(4242)
    with pytest.raises(srp.InvalidArgError, match="index"):
        catalog.object_info(99)
    with pytest.raises(srp.InvalidArgError):
        srp.Catalog.load("x.json", options=object())


def test_catalog_options(tableware_dir):
    with srp.Catalog.load(tableware_dir / "catalog.json", srp.CatalogOptions(lod_triangles=[200, 0, 0, 0])) as c:
        assert c.object_info(0).num_lods == 1


def _placements(scene):
    return [(o.object_id, o.pose) for o in scene.objects()]


def test_render_demo(catalog, demo_scene):
    k = demo_scene.intrinsics()
    depth, labels = srp.render(catalog, k, _placements(demo_scene), srp.RenderOptions(threads=1))
    assert depth.dtype == np.float32 and depth.shape == (480, 640)
    assert labels.dtype == np.int32 and labels.shape == (480, 640)
    assert set(np.unique(labels)) == set(range(-1, len(demo_scene)))
    hit = labels >= 0
    assert np.all(depth[hit] > 0.5) and np.all(depth[~hit] == 0)
    # Half resolution, caller buffers, depth only.
    out = np.zeros((240, 320), np.float32)
    d2, l2 = srp.render(catalog, k, _placements(demo_scene), srp.RenderOptions(out_width=320, out_height=240),
                        labels=False, out_depth=out)
    assert d2 is out and l2 is None and out.max() > 0
    # A region of interest at its own size.
    d4, _ = srp.render(catalog, k, _placements(demo_scene),
                       srp.RenderOptions(roi_x=100, roi_y=100, roi_width=200, roi_height=150))
    assert d4.shape == (150, 200)
    np.testing.assert_array_equal(d4, depth[100:250, 100:300])
    # Compositing over a background: a far plane everywhere.
    bg = np.full((480, 640), 2.0, np.float32)
    d3, l3 = srp.render(catalog, k, _placements(demo_scene), background_depth=bg)
    assert np.all(d3[~hit] == 2.0) and np.all(l3[~hit] == -1)


def test_render_empty_and_tuple_intrinsics(catalog):
    depth, labels = srp.render(catalog, (500.0, 500.0, 32.0, 24.0, 64, 48), [])
    assert depth.shape == (48, 64) and not depth.any() and np.all(labels == -1)


def test_render_bad_input(catalog, demo_scene):
    k = demo_scene.intrinsics()
    pose = demo_scene.get(0).pose
    with pytest.raises(srp.NotFoundError, match="4242"):
        srp.render(catalog, k, [(4242, pose)])
    with pytest.raises(srp.InvalidArgError, match="7 numbers"):
        srp.render(catalog, k, [(1, pose[:6])])
    nan = pose.copy()
    nan[0] = np.nan
    with pytest.raises(srp.InvalidArgError, match="placements"):
        srp.render(catalog, k, [(1, nan)])
    with pytest.raises(srp.InvalidArgError, match="float32"):
        srp.render(catalog, k, [(1, pose)], out_depth=np.zeros((480, 640), np.float64))
    with pytest.raises(srp.InvalidArgError, match="shape"):
        srp.render(catalog, k, [(1, pose)], out_labels=np.zeros((10, 10), np.int32))
    with pytest.raises(srp.InvalidArgError, match="background_depth"):
        srp.render(catalog, k, [(1, pose)], background_depth=np.zeros((480, 640), np.uint16))
    with pytest.raises(srp.InvalidArgError, match="intrinsics"):
        srp.render(catalog, (1, 2, 3), [(1, pose)])
