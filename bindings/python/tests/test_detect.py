"""The built-in LINEMOD detector: create (built and cached), detect, detections into estimate."""
import numpy as np
import pytest

import srp

BOX = 7


def _world(catalog, demo_scene):
    k = demo_scene.intrinsics()
    box = [o for o in demo_scene.objects() if o.object_id == BOX][0]
    depth, labels = srp.render(catalog, k, [(BOX, box.pose)])
    return k, box, depth, labels


def _options(box):
    d = float(np.linalg.norm(box.pose[:3]))
    return srp.DetectorOptions(view_points=12, in_plane_steps=1, num_distances=1, min_distance=d,
                               max_distance=d, match_threshold=60, threads=1)


def test_detect_and_estimate(catalog, demo_scene, tmp_path):
    k, box, depth, labels = _world(catalog, demo_scene)
    cache = tmp_path / "templates.yml.gz"
    seen = []
    with srp.Detector.create_linemod(catalog, k, _options(box), cache,
                                     progress=lambda f: seen.append(f)) as det:
        info = det.info()
        assert info.from_cache == 0 and info.num_templates > 0 and info.num_classes >= 1
        assert seen and all(0 <= f <= 1 for f in seen)
        frame = srp.Frame(k, depth, camera_from_table=demo_scene.camera_from_table())
        with srp.detect(det, catalog, frame) as found:
            got = found.get()
    assert cache.exists()
    for d in got:
        assert d.width > 0 and d.height > 0 and len(d.class_ids) == len(d.class_scores) >= 1
        assert all(0 < s <= 1 for s in d.class_scores)
    with srp.Detector.create_linemod(catalog, k, _options(box), cache) as again:
        assert again.info().from_cache == 1
        with srp.detect(again, catalog, frame) as found:
            same = found.get()
            assert len(found) == len(got)
    assert [(d.x, d.y, d.width, d.height, d.class_ids, d.class_scores) for d in same] == \
        [(d.x, d.y, d.width, d.height, d.class_ids, d.class_scores) for d in got]
    if got:
        opts = srp.EstimateOptions(mode=srp.SRP_MODE_3DOF, particles=20, iterations=10)
        with srp.estimate(catalog, frame, got, 1, opts) as scene:
            assert len(scene) == 1


def test_detector_errors(catalog, demo_scene, tableware_dir, tmp_path):
    k, box, depth, _ = _world(catalog, demo_scene)
    with pytest.raises(srp.InvalidArgError, match="view_points"):
        srp.Detector.create_linemod(catalog, k, srp.DetectorOptions(view_points=0))
    with pytest.raises(srp.InvalidArgError, match="srp.DetectorOptions"):
        srp.Detector.create_linemod(catalog, k, srp.EstimateOptions())
    with pytest.raises(srp.CancelledError):
        srp.Detector.create_linemod(catalog, k, _options(box), progress=lambda f: True)
    one = tmp_path / "box_only.json"
    one.write_text('{"objects": [{"id": 7, "name": "box", "mesh": "%s", "unit_scale": 1}]}'
                   % (tableware_dir / "box.ply").as_posix())
    cache = tmp_path / "t.yml.gz"
    with srp.Detector.create_linemod(catalog, k, _options(box), cache) as det, \
            srp.Catalog.load(one) as other:
        frame = srp.Frame(k, depth)
        with pytest.raises(srp.InvalidArgError, match="another catalog"):
            srp.detect(det, other, frame)
        with pytest.raises(srp.InvalidArgError, match="another catalog"):
            srp.Detector.create_linemod(other, k, _options(box), cache)
        small = srp.Frame((k.fx, k.fy, k.cx, k.cy, 64, 48), np.zeros((48, 64), np.float32))
        with pytest.raises(srp.InvalidArgError, match="intrinsics"):
            srp.detect(det, catalog, small)
        with pytest.raises(srp.InvalidArgError, match="srp.Frame"):
            srp.detect(det, catalog, None)


def test_segment_detector_proposes_the_demo_objects(catalog, demo_scene):
    k, box, depth, _ = _world(catalog, demo_scene)
    with srp.Detector.create_segment(catalog, srp.SegmentOptions(top_k=2)) as det:
        info = det.info()
        assert info.kind == srp.SRP_DETECTOR_SEGMENT and info.num_templates == 0
        frame = srp.Frame(k, depth, camera_from_table=demo_scene.camera_from_table())
        with srp.detect(det, catalog, frame) as found:
            got = found.get()
            dropped = found.dropped()
    assert got, "the demo scene's objects stand on the table"
    for d in got:
        assert d.width > 0 and d.height > 0 and 1 <= len(d.class_ids) <= 2
    assert all(reason for *_, reason in dropped)
    with pytest.raises(srp.InvalidArgError, match="top_k"):
        srp.Detector.create_segment(catalog, srp.SegmentOptions(top_k=0))
    with pytest.raises(srp.InvalidArgError, match="srp.SegmentOptions"):
        srp.Detector.create_segment(catalog, srp.DetectorOptions())
