"""Scenes, frames and srp_estimate (kept small: one object, few particles)."""
import json

import numpy as np
import pytest

import srp

BOX = 7


def test_scene_roundtrip(data, tmp_path):
    with srp.Scene.load_json(data / "tray_init.json") as s:
        objs = s.objects()
        assert [o.object_id for o in objs] == [1, 2, 3, 4, 6]
        t = s.camera_from_table()
        k = s.intrinsics()
        assert (k.width, k.height) == (640, 480)
        doc = json.loads(s.to_json())
        assert len(doc["objects"]) == 5
        s.save_json(tmp_path / "s.json")
    with srp.Scene.create([(o.object_id, o.pose) for o in objs], k, t) as s2:
        assert len(s2) == 5 and s2.get(2).score == 1.0
        np.testing.assert_allclose(s2.get(3).pose, objs[3].pose, atol=1e-9)
    with srp.Scene.load_json(tmp_path / "s.json") as s3:
        np.testing.assert_allclose(s3.get(0).pose, objs[0].pose, atol=1e-6)


def test_scene_errors():
    with srp.Scene.create([]) as empty:
        assert len(empty) == 0
        with pytest.raises(srp.NotFoundError):
            empty.camera_from_table()
        with pytest.raises(srp.InvalidArgError):
            empty.get(0)
        with pytest.raises(srp.NotFoundError):
            empty.estimate_info()
    with pytest.raises(srp.InvalidArgError):
        srp.Scene.create([(1, [0, 0, 1, 0, 0, 0, 0])])  # zero quaternion
    with pytest.raises(srp.InvalidArgError, match="object_id, pose"):
        srp.Scene.create([1, 2])


def test_frame_checks():
    k = (500.0, 500.0, 32.0, 24.0, 64, 48)
    srp.Frame(k, np.zeros((48, 64), np.uint16)).validate()
    srp.Frame(k, np.zeros((48, 64), np.float32), color=np.zeros((48, 64, 3), np.uint8)).validate()
    wide = np.zeros((48, 128), np.float32)
    srp.Frame(k, wide[:, ::2]).validate()  # strided columns: copied to contiguous rows
    srp.Frame(k, np.zeros((96, 64), np.float32)[::2]).validate()  # strided rows: borrowed
    with pytest.raises(srp.InvalidArgError, match="dtype float64"):
        srp.Frame(k, np.zeros((48, 64)))
    with pytest.raises(srp.InvalidArgError, match="shape"):
        srp.Frame(k, np.zeros((48, 64), np.float32), color=np.zeros((48, 64), np.uint8))
    with pytest.raises(srp.InvalidArgError, match="numpy array"):
        srp.Frame(k, [[0.0]])
    with pytest.raises(srp.InvalidArgError, match="color"):  # library: colour size != depth size
        srp.Frame(k, np.zeros((48, 64), np.float32), color=np.zeros((10, 10, 3), np.uint8)).validate()


def _box_world(catalog, demo_scene):
    """The demo world's camera and the box where the demo scene has it, rendered alone."""
    k = demo_scene.intrinsics()
    box = [o for o in demo_scene.objects() if o.object_id == BOX][0]
    depth, labels = srp.render(catalog, k, [(BOX, box.pose)])
    ys, xs = np.nonzero(labels == 0)
    det = srp.Detection(xs.min() - 3, ys.min() - 3, xs.ptp() + 7, ys.ptp() + 7, label=BOX, score=0.9)
    frame = srp.Frame(k, depth, camera_from_table=demo_scene.camera_from_table())
    return frame, det, box


def test_estimate_demo_world(catalog, demo_scene):
    frame, det, truth = _box_world(catalog, demo_scene)
    opts = srp.EstimateOptions(mode=srp.SRP_MODE_3DOF, particles=60, iterations=60, seed=3)
    seen = []
    with srp.estimate(catalog, frame, [det], 1, opts, progress=lambda f: seen.append(f)) as scene:
        assert len(scene) == 1
        got = scene.get(0)
        assert got.object_id == BOX and 0 <= got.score <= 1
        assert np.linalg.norm(got.pose[:3] - truth.pose[:3]) < 0.03
        info = scene.estimate_info()
        assert info.num_hypotheses == 1 and info.num_candidates == 1
        assert scene.hypothesis_log_likelihood(0) <= 0
    assert seen and all(0 <= f <= 1 for f in seen)


def test_estimate_class_scores(catalog, demo_scene):
    frame, det, _ = _box_world(catalog, demo_scene)
    det.class_ids, det.class_scores = [3, BOX], [0.1, 0.8]
    opts = srp.EstimateOptions(particles=20, iterations=10)
    with srp.estimate(catalog, frame, [det], 1, opts) as scene:
        assert scene.get(0).object_id == BOX


def test_estimate_cancel_and_callback_errors(catalog, demo_scene):
    frame, det, _ = _box_world(catalog, demo_scene)
    opts = srp.EstimateOptions(particles=20, iterations=20)
    with pytest.raises(srp.CancelledError):
        srp.estimate(catalog, frame, [det], 1, opts, progress=lambda f: True)

    def boom(f):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback") as e:
        srp.estimate(catalog, frame, [det], 1, opts, progress=boom)
    assert isinstance(e.value.__cause__, srp.CancelledError)
    assert opts.progress is None or not opts.progress  # the caller's options are untouched


def test_estimate_bad_input(catalog, demo_scene):
    frame, det, _ = _box_world(catalog, demo_scene)
    opts = srp.EstimateOptions(particles=20, iterations=10)
    with pytest.raises(srp.NoSolutionError):
        srp.estimate(catalog, frame, [], 1, opts)
    with pytest.raises(srp.InvalidArgError, match="num_objects"):
        srp.estimate(catalog, frame, [det], 0, opts)
    with pytest.raises(srp.NotFoundError):
        srp.estimate(catalog, frame, [srp.Detection(10, 10, 50, 50, label=4242)], 1, opts)
    with pytest.raises(srp.InvalidArgError, match="mode"):
        srp.estimate(catalog, frame, [det], 1, srp.EstimateOptions(mode=9))
    with pytest.raises(srp.InvalidArgError, match="srp.Detection"):
        srp.estimate(catalog, frame, [(1, 2, 3, 4)], 1, opts)
    with pytest.raises(srp.InvalidArgError, match="srp.Frame"):
        srp.estimate(catalog, None, [det], 1, opts)
    with pytest.raises(srp.InvalidArgError, match="callable"):
        srp.estimate(catalog, frame, [det], 1, opts, progress=3)


def test_scene_settle(catalog):
    # The camera frame is the table's here; a plate 7 cm up with nothing under it, a mug floating.
    table = [0, 0, 0, 1, 0, 0, 0]
    with srp.Scene.create([(2, [0.1, 0.05, 0.07, 1, 0, 0, 0]), (4, [-0.15, 0, 0.04, 1, 0, 0, 0])],
                          None, table) as seen:
        with seen.settle(catalog, [2, 3, 4]) as settled:
            objs = {o.object_id: o.pose for o in settled.objects()}
            assert sorted(objs) == [2, 3, 4]
            np.testing.assert_allclose(objs[3][:2], [0.1, 0.05], atol=0.02)  # the bowl under the plate
            assert abs(objs[3][2]) < 0.005 and abs(objs[4][2]) < 0.005
        with pytest.raises(srp.NotFoundError, match="known_ids"):
            seen.settle(catalog, [4242])
