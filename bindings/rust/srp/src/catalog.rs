//! Object catalogs (srp_catalog_*, srp_tableware_write) and depth rendering (srp_render).
use std::path::Path;
use std::ptr;

use crate::error::{check, Error, Result};
use crate::sys;
use crate::util::{count, handle, index, path, string};
use crate::{Intrinsics, Pose};

/// srp_catalog_options with the library's defaults (srp_catalog_options_init); fields via Deref.
#[derive(Debug, Clone, Copy)]
pub struct CatalogOptions(pub sys::srp_catalog_options);

impl Default for CatalogOptions {
    fn default() -> Self {
        let mut o = sys::srp_catalog_options::default();
        // SAFETY: a valid out pointer.
        unsafe { sys::srp_catalog_options_init(&mut o) };
        CatalogOptions(o)
    }
}
crate::util_deref!(CatalogOptions, sys::srp_catalog_options);

handle!(
    /// An immutable object catalog: Send + Sync (the header allows use from many threads).
    Catalog, sys::srp_catalog, sys::srp_catalog_destroy
);
// SAFETY: a catalog is immutable after load and documented as shareable between threads.
unsafe impl Send for Catalog {}
unsafe impl Sync for Catalog {}

/// What the catalog knows of one object (srp_object_info, strings copied).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectInfo {
    pub id: i32,
    pub name: String,
    pub mesh_path: String,
    pub unit_scale: f64,
    pub symmetry: sys::srp_symmetry,
    pub symmetry_axis: [f64; 3],
    pub num_symmetries: i32,
    pub support: sys::srp_support,
    pub num_vertices: i32,
    pub num_triangles: i32,
    pub bbox_min: [f64; 3],
    pub bbox_max: [f64; 3],
    pub diameter: f64,
    pub num_grasps: i32,
    pub has_proximity_region: bool,
    pub num_lods: i32,
    pub symmetry_axis_point: [f64; 3],
}

/// srp_tableware_write without loading: the built-in tableware (PLY + catalog.json) into `dir`.
pub fn tableware_write(dir: &Path) -> Result<()> {
    let d = path(dir)?;
    // SAFETY: a valid C string; out may be NULL.
    check(unsafe { sys::srp_tableware_write(d.as_ptr(), ptr::null_mut()) })
}

impl Catalog {
    /// srp_catalog_load: a catalog JSON file or a BOP models folder.
    pub fn load(file: &Path, options: Option<&CatalogOptions>) -> Result<Catalog> {
        let p = path(file)?;
        let mut out = ptr::null_mut();
        let o = options.map_or(ptr::null(), |o| &o.0 as *const _);
        check(unsafe { sys::srp_catalog_load(p.as_ptr(), o, &mut out) })?;
        Catalog::from_out(out)
    }

    /// srp_tableware_write with loading: writes the built-in tableware into `dir` and loads it.
    pub fn tableware(dir: &Path) -> Result<Catalog> {
        let d = path(dir)?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_tableware_write(d.as_ptr(), &mut out) })?;
        Catalog::from_out(out)
    }

    /// srp_catalog_count.
    pub fn count(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_catalog_count(self.as_ptr(), n) })
    }

    /// srp_catalog_find: the index of the object with this id (ErrorKind::NotFound otherwise).
    pub fn find(&self, object_id: i32) -> Result<usize> {
        let mut i = -1;
        check(unsafe { sys::srp_catalog_find(self.as_ptr(), object_id, &mut i) })?;
        Ok(i as usize)
    }

    /// srp_catalog_object_info.
    pub fn object_info(&self, i: usize) -> Result<ObjectInfo> {
        let mut o = sys::srp_object_info {
            struct_size: std::mem::size_of::<sys::srp_object_info>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_catalog_object_info(self.as_ptr(), index(i)?, &mut o) })?;
        Ok(ObjectInfo {
            id: o.id,
            name: string(o.name),
            mesh_path: string(o.mesh_path),
            unit_scale: o.unit_scale,
            symmetry: o.symmetry,
            symmetry_axis: o.symmetry_axis,
            num_symmetries: o.num_symmetries,
            support: o.support,
            num_vertices: o.num_vertices,
            num_triangles: o.num_triangles,
            bbox_min: o.bbox_min,
            bbox_max: o.bbox_max,
            diameter: o.diameter,
            num_grasps: o.num_grasps,
            has_proximity_region: o.has_proximity_region != 0,
            num_lods: o.num_lods,
            symmetry_axis_point: o.symmetry_axis_point,
        })
    }

    /// srp_catalog_grasp: object_from_gripper.
    pub fn grasp(&self, i: usize, grasp: usize) -> Result<Pose> {
        let mut p = Pose::default();
        check(unsafe { sys::srp_catalog_grasp(self.as_ptr(), index(i)?, index(grasp)?, &mut p) })?;
        Ok(p)
    }

    /// srp_catalog_symmetry: a discrete symmetry transform (object_from_object).
    pub fn symmetry(&self, i: usize, symmetry: usize) -> Result<Pose> {
        let mut p = Pose::default();
        check(unsafe { sys::srp_catalog_symmetry(self.as_ptr(), index(i)?, index(symmetry)?, &mut p) })?;
        Ok(p)
    }
}

/// srp_render_options with the library's defaults (srp_render_options_init); fields via Deref.
#[derive(Debug, Clone, Copy)]
pub struct RenderOptions(pub sys::srp_render_options);

impl Default for RenderOptions {
    fn default() -> Self {
        let mut o = sys::srp_render_options::default();
        unsafe { sys::srp_render_options_init(&mut o) };
        RenderOptions(o)
    }
}
crate::util_deref!(RenderOptions, sys::srp_render_options);

pub type Placement = sys::srp_placement;

/// Caller buffers for srp_render: out_width * out_height elements each, row-major; either output
/// may be None; backgrounds (same size) composite the render over them.
#[derive(Default)]
pub struct RenderTarget<'a> {
    pub depth: Option<&'a mut [f32]>,
    pub labels: Option<&'a mut [i32]>,
    pub background_depth: Option<&'a [f32]>,
    pub background_labels: Option<&'a [i32]>,
}

/// A render made by [`render`]: depth in metres (0 = nothing), labels = placement index (-1).
#[derive(Debug, Clone)]
pub struct Render {
    pub width: usize,
    pub height: usize,
    pub depth: Vec<f32>,
    pub labels: Vec<i32>,
}

/// The output size the header documents: out_* when > 0, else the ROI's, else the image's.
pub fn output_size(k: &Intrinsics, o: Option<&RenderOptions>) -> (usize, usize) {
    let whole = o.map_or(true, |o| o.roi_width == 0);
    let pick = |out: i32, roi: i32, full: i32| {
        (if out > 0 {
            out
        } else if whole {
            full
        } else {
            roi
        })
        .max(0) as usize
    };
    match o {
        Some(o) => (pick(o.out_width, o.roi_width, k.width), pick(o.out_height, o.roi_height, k.height)),
        None => (k.width.max(0) as usize, k.height.max(0) as usize),
    }
}

/// srp_render into caller buffers (capacities are the slices' lengths).
pub fn render_into(
    catalog: &Catalog,
    k: &Intrinsics,
    placements: &[Placement],
    options: Option<&RenderOptions>,
    target: RenderTarget<'_>,
) -> Result<()> {
    let mut out = sys::srp_render_output::default();
    if let Some(d) = target.depth {
        out.depth = d.as_mut_ptr();
        out.depth_capacity = d.len();
    }
    if let Some(l) = target.labels {
        out.labels = l.as_mut_ptr();
        out.labels_capacity = l.len();
    }
    let (w, h) = output_size(k, options);
    for (name, len) in [
        ("background_depth", target.background_depth.map(|b| b.len())),
        ("background_labels", target.background_labels.map(|b| b.len())),
    ] {
        if let Some(len) = len {
            if len < w * h {
                return Err(Error::invalid(format!("render: {name} has {len} elements, the output {w}x{h}")));
            }
        }
    }
    out.background_depth = target.background_depth.map_or(ptr::null(), |b| b.as_ptr());
    out.background_labels = target.background_labels.map_or(ptr::null(), |b| b.as_ptr());
    let o = options.map_or(ptr::null(), |o| &o.0 as *const _);
    // SAFETY: every pointer is valid for the call with the capacities given.
    check(unsafe { sys::srp_render(catalog.as_ptr(), k, placements.as_ptr(), placements.len(), o, &out) })
}

/// srp_render into new buffers of the output size.
pub fn render(
    catalog: &Catalog,
    k: &Intrinsics,
    placements: &[Placement],
    options: Option<&RenderOptions>,
) -> Result<Render> {
    let (width, height) = output_size(k, options);
    let mut r = Render { width, height, depth: vec![0.0; width * height], labels: vec![-1; width * height] };
    render_into(
        catalog,
        k,
        placements,
        options,
        RenderTarget { depth: Some(&mut r.depth), labels: Some(&mut r.labels), ..Default::default() },
    )?;
    Ok(r)
}
