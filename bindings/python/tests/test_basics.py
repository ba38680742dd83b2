"""Versions, errors, library loading, handle lifetime, options structs."""
import ctypes
import gc
import os
import subprocess
import sys

import pytest

import srp
from srp import _ffi


def test_version():
    assert srp.version() == srp.SRP_VERSION_NUMBER
    assert srp.version_string() == srp.__version__
    assert srp.status_str(srp.SRP_E_IO).startswith("SRP_E_IO")


def test_error_families():
    assert issubclass(srp.InvalidArgError, srp.SrpError) and issubclass(srp.InvalidArgError, ValueError)
    classes = [srp.InvalidArgError, srp.NotFoundError, srp.IoError, srp.FormatError,
               srp.BufferTooSmallError, srp.NoSolutionError, srp.TimedOutError, srp.CancelledError,
               srp.BackendError, srp.InternalError]
    assert [c.status for c in classes] == list(range(-1, -11, -1))


def test_error_carries_last_error(tmp_path):
    with pytest.raises(srp.NotFoundError) as e:
        srp.Catalog.load(tmp_path / "missing.json")
    assert e.value.status == srp.SRP_E_NOT_FOUND
    assert "srp_catalog_load" in str(e.value) and "missing.json" in e.value.message
    assert srp.last_error() == e.value.message
    srp.clear_error()
    assert srp.last_error() == ""


def test_bad_json_is_format_error(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text("{ not json")
    with pytest.raises(srp.FormatError):
        srp.Scene.load_json(p)


def test_library_not_found_is_clear():
    env = dict(os.environ, SRP_LIBRARY="/nonexistent/libsrp.so")
    code = "import srp\ntry:\n srp.version()\nexcept srp.LibraryNotFoundError as e:\n print('ERR', e)\n"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert "ERR SRP_LIBRARY=/nonexistent/libsrp.so could not be loaded" in out.stdout, out.stderr


def test_close_is_idempotent_and_use_after_close_raises(tableware_dir):
    c = srp.Catalog.load(tableware_dir / "catalog.json")
    assert not c.closed
    c.close()
    c.close()
    assert c.closed and "closed" in repr(c)
    with pytest.raises(srp.ClosedError, match="Catalog is closed"):
        c.count()
    with pytest.raises(srp.ClosedError):
        srp.render(c, (500, 500, 32, 24, 64, 48), [])


def test_context_manager_and_del(tableware_dir, data):
    with srp.Scene.load_json(data / "tray_init.json") as s:
        assert len(s) == 5
    assert s.closed
    s2 = srp.Scene.load_json(data / "tray_init.json")
    del s2
    gc.collect()  # __del__ destroyed it; nothing to observe but no crash


def test_wrong_handle_type(catalog, data):
    with srp.Scene.load_json(data / "tray_init.json") as s:
        with pytest.raises(srp.InvalidArgError, match="expected srp.Catalog"):
            srp.SceneGraph.build(s, s)


def test_options_structs():
    o = srp.EstimateOptions(particles=10, lambda_=1000.0)
    assert o.struct_size == ctypes.sizeof(_ffi.srp_estimate_options)
    assert o.particles == 10 and getattr(o, "lambda") == 1000.0
    assert o.iterations == 400  # from srp_estimate_options_init
    assert o.turn_check == 1 and o.table_support == 1 and o.min_box_span == 0.0 and o.refine_sweeps == 1
    r = srp.RenderOptions()
    assert r.struct_size == ctypes.sizeof(_ffi.srp_render_options) and r.backend == srp.SRP_RENDER_CPU
    assert list(srp.CatalogOptions().lod_triangles)[:2] == [1000, 300]
    with pytest.raises(srp.InvalidArgError, match="unknown field"):
        srp.PlanOptions(plannr=1)
    assert "particles=10" in repr(o)
    with pytest.raises(srp.InvalidArgError, match="lod_triangles"):
        srp.CatalogOptions(lod_triangles=[1, 2])
    with pytest.raises(srp.InvalidArgError, match="particles"):
        srp.EstimateOptions(particles="many")


def test_log_callback():
    got = []
    srp.set_log_callback(lambda level, msg: got.append((level, msg)), srp.SRP_LOG_DEBUG)
    srp.set_log_callback(lambda level, msg: 1 / 0, srp.SRP_LOG_DEBUG)  # a raising one is caught
    srp.set_log_callback(None)
    with pytest.raises(srp.InvalidArgError):
        srp.set_log_callback(print, 99)
    with pytest.raises(srp.InvalidArgError):
        srp.set_log_callback(42)
