//! Scene graphs: srp_scene_graph_*.
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Result};
use crate::scene::Scene;
use crate::sys;
use crate::util::{count, flat_pairs, get_string, handle, index, string};

pub type GraphEdge = sys::srp_graph_edge;

/// srp_scene_graph_options with the library's defaults; fields via Deref. `near_pairs` (parent id,
/// child id) replaces the raw near_pairs / num_near_pairs fields at call time.
#[derive(Debug, Clone)]
pub struct SceneGraphOptions {
    pub raw: sys::srp_scene_graph_options,
    pub near_pairs: Vec<(i32, i32)>,
}

impl Default for SceneGraphOptions {
    fn default() -> Self {
        let mut raw = sys::srp_scene_graph_options::default();
        unsafe { sys::srp_scene_graph_options_init(&mut raw) };
        SceneGraphOptions { raw, near_pairs: Vec::new() }
    }
}

impl std::ops::Deref for SceneGraphOptions {
    type Target = sys::srp_scene_graph_options;
    fn deref(&self) -> &Self::Target {
        &self.raw
    }
}
impl std::ops::DerefMut for SceneGraphOptions {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.raw
    }
}

impl SceneGraphOptions {
    /// The raw struct pointing into `flat` (which must outlive its use).
    pub(crate) fn to_raw(&self, flat: &mut Vec<i32>) -> sys::srp_scene_graph_options {
        *flat = flat_pairs(&self.near_pairs);
        let mut r = self.raw;
        r.near_pairs = if flat.is_empty() { ptr::null() } else { flat.as_ptr() };
        r.num_near_pairs = self.near_pairs.len() as i32;
        r
    }
}

/// One node (srp_graph_node, name copied).
#[derive(Debug, Clone, PartialEq)]
pub struct GraphNode {
    pub kind: sys::srp_node_kind,
    pub scene_index: i32,
    pub object_id: i32,
    pub name: String,
    pub parent: i32,
    pub child: i32,
    pub clear: bool,
    pub supported: bool,
    pub centroid: [f64; 3],
}

handle!(
    /// An immutable scene graph: Send + Sync.
    SceneGraph, sys::srp_scene_graph, sys::srp_scene_graph_destroy
);
// SAFETY: immutable after build; documented as readable from many threads.
unsafe impl Send for SceneGraph {}
unsafe impl Sync for SceneGraph {}

impl SceneGraph {
    /// srp_scene_graph_build.
    pub fn build(catalog: &Catalog, scene: &Scene, options: Option<&SceneGraphOptions>) -> Result<SceneGraph> {
        let mut flat = Vec::new();
        let raw = options.map(|o| o.to_raw(&mut flat));
        let o = raw.as_ref().map_or(ptr::null(), |r| r as *const _);
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_scene_graph_build(catalog.as_ptr(), scene.as_ptr(), o, &mut out) })?;
        SceneGraph::from_out(out)
    }

    pub fn node_count(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_scene_graph_node_count(self.as_ptr(), n) })
    }

    /// srp_scene_graph_node (node 0 is the table).
    pub fn node(&self, i: usize) -> Result<GraphNode> {
        let mut n = sys::srp_graph_node {
            struct_size: std::mem::size_of::<sys::srp_graph_node>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_scene_graph_node(self.as_ptr(), index(i)?, &mut n) })?;
        Ok(GraphNode {
            kind: n.kind,
            scene_index: n.scene_index,
            object_id: n.object_id,
            name: string(n.name),
            parent: n.parent,
            child: n.child,
            clear: n.clear != 0,
            supported: n.supported != 0,
            centroid: n.centroid,
        })
    }

    pub fn edge_count(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_scene_graph_edge_count(self.as_ptr(), n) })
    }

    /// srp_scene_graph_edge: relation(from, to) over node indices.
    pub fn edge(&self, i: usize) -> Result<GraphEdge> {
        let mut e = GraphEdge::default();
        check(unsafe { sys::srp_scene_graph_edge(self.as_ptr(), index(i)?, &mut e) })?;
        Ok(e)
    }

    pub fn nodes(&self) -> Result<Vec<GraphNode>> {
        (0..self.node_count()?).map(|i| self.node(i)).collect()
    }

    pub fn edges(&self) -> Result<Vec<GraphEdge>> {
        (0..self.edge_count()?).map(|i| self.edge(i)).collect()
    }

    /// srp_scene_graph_to_json.
    pub fn to_json(&self) -> Result<String> {
        get_string(|b, c, n| unsafe { sys::srp_scene_graph_to_json(self.as_ptr(), b, c, n) })
    }

    /// srp_scene_graph_to_dot.
    pub fn to_dot(&self) -> Result<String> {
        get_string(|b, c, n| unsafe { sys::srp_scene_graph_to_dot(self.as_ptr(), b, c, n) })
    }
}
