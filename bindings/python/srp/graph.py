"""Scene graphs: srp_scene_graph_*."""
from __future__ import annotations

import ctypes
from typing import List, Optional, Sequence, Tuple

from . import _ffi
from ._core import (Handle, Options, bad, check, get_count, get_string, handle_arg, int_pairs, sized,
                    to_record)
from .catalog import Catalog
from .scene import Scene
from ._lib import lib


class SceneGraphOptions(Options, _ffi.srp_scene_graph_options):
    """srp_scene_graph_options, filled by srp_scene_graph_options_init. Fields: contact_tolerance,
    table_tolerance, axis_tolerance, footprint_band, lod, near_enabled, near_use_regions,
    near_factor; near_pairs=[(parent_id, child_id), ...] (kept alive by this object)."""
    _init = "srp_scene_graph_options_init"

    def _set(self, name, value):
        if name == "near_pairs":
            self.set_near_pairs(value)
        elif name == "num_near_pairs":
            raise bad("SceneGraphOptions: set near_pairs, not num_near_pairs")
        else:
            Options._set(self, name, value)

    def set_near_pairs(self, pairs: Sequence[Tuple[int, int]]) -> None:
        """Pairs that are always near: [(parent_id, child_id), ...] or None."""
        arr, n = int_pairs(pairs, "SceneGraphOptions.near_pairs")
        self._near = arr
        self.near_pairs = arr
        self.num_near_pairs = n


class SceneGraph(Handle):
    """srp_scene_graph: immutable once built (may be read from many threads)."""

    _ctype = _ffi.srp_scene_graph
    _destroy = "srp_scene_graph_destroy"

    @classmethod
    def build(cls, catalog: Catalog, scene: Scene, options: Optional[SceneGraphOptions] = None) -> SceneGraph:
        """srp_scene_graph_build. options: SceneGraphOptions or None."""
        if options is not None and not isinstance(options, SceneGraphOptions):
            raise bad("SceneGraph.build: options must be srp.SceneGraphOptions")
        out = cls._out()
        cat = handle_arg(catalog, Catalog, "SceneGraph.build: catalog")
        sc = handle_arg(scene, Scene, "SceneGraph.build: scene")
        check(lib().srp_scene_graph_build(cat, sc, options, ctypes.byref(out)))
        return cls._adopt(out)

    def node_count(self) -> int:
        """srp_scene_graph_node_count."""
        return get_count(lib().srp_scene_graph_node_count, self._handle)

    def node(self, index: int) -> tuple:
        """srp_scene_graph_node as a GraphNode record (node 0 is the table)."""
        n = sized(_ffi.srp_graph_node)
        check(lib().srp_scene_graph_node(self._handle, int(index), ctypes.byref(n)))
        return to_record(n, "GraphNode")

    def edge_count(self) -> int:
        """srp_scene_graph_edge_count."""
        return get_count(lib().srp_scene_graph_edge_count, self._handle)

    def edge(self, index: int) -> tuple:
        """srp_scene_graph_edge as a GraphEdge record (relation, from_, to, contact_distance)."""
        e = sized(_ffi.srp_graph_edge)
        check(lib().srp_scene_graph_edge(self._handle, int(index), ctypes.byref(e)))
        return to_record(e, "GraphEdge")

    def nodes(self) -> List[tuple]:
        return [self.node(i) for i in range(self.node_count())]

    def edges(self) -> List[tuple]:
        return [self.edge(i) for i in range(self.edge_count())]

    def to_json(self) -> str:
        """srp_scene_graph_to_json."""
        return get_string(lib().srp_scene_graph_to_json, self._handle)

    def to_dot(self) -> str:
        """srp_scene_graph_to_dot (Graphviz)."""
        return get_string(lib().srp_scene_graph_to_dot, self._handle)
