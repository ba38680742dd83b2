//! Raw FFI declarations of libsrp's C ABI, one to one with `include/srp/srp.h`.
//!
//! Everything here is `unsafe` to call and follows the header's rules (see its comments and the
//! docs/c_api.md): statuses are `srp_status` (0 = `SRP_OK`), handles are opaque pointers freed
//! with their `srp_X_destroy`, options structs start with `struct_size` and are filled by
//! `srp_X_options_init`. Struct layouts are checked against the C compiler's by generated tests
//! (build.rs); `scripts/check_bindings.py` checks names, argument lists and fields against the
//! header. Adding a header function is one line in the `extern "C"` block below.
#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_int, c_void};

// ---- Versions -----------------------------------------------------------------------------------
pub const SRP_VERSION_MAJOR: u32 = 0;
pub const SRP_VERSION_MINOR: u32 = 1;
pub const SRP_VERSION_PATCH: u32 = 0;
pub const SRP_VERSION_NUMBER: u32 = SRP_VERSION_MAJOR * 10000 + SRP_VERSION_MINOR * 100 + SRP_VERSION_PATCH;

// ---- Status codes ---------------------------------------------------------------------------------
pub type srp_status = i32;
pub const SRP_OK: srp_status = 0;
pub const SRP_E_INVALID_ARG: srp_status = -1;
pub const SRP_E_NOT_FOUND: srp_status = -2;
pub const SRP_E_IO: srp_status = -3;
pub const SRP_E_FORMAT: srp_status = -4;
pub const SRP_E_BUFFER_TOO_SMALL: srp_status = -5;
pub const SRP_E_NO_SOLUTION: srp_status = -6;
pub const SRP_E_TIMEOUT: srp_status = -7;
pub const SRP_E_CANCELLED: srp_status = -8;
pub const SRP_E_BACKEND: srp_status = -9;
pub const SRP_E_INTERNAL: srp_status = -10;

// ---- Logging ------------------------------------------------------------------------------------
pub type srp_log_level = i32;
pub const SRP_LOG_DEBUG: srp_log_level = 0;
pub const SRP_LOG_INFO: srp_log_level = 1;
pub const SRP_LOG_WARN: srp_log_level = 2;
pub const SRP_LOG_ERROR: srp_log_level = 3;
pub const SRP_LOG_OFF: srp_log_level = 4;
pub type srp_log_fn = Option<unsafe extern "C" fn(level: srp_log_level, message: *const c_char, user: *mut c_void)>;

// ---- Geometry and images --------------------------------------------------------------------------
pub type srp_depth_format = i32;
pub const SRP_DEPTH_U16: srp_depth_format = 0;
pub const SRP_DEPTH_F32: srp_depth_format = 1;
pub type srp_pixel_format = i32;
pub const SRP_PIXEL_RGB8: srp_pixel_format = 0;
pub const SRP_PIXEL_BGR8: srp_pixel_format = 1;

// ---- Catalog ------------------------------------------------------------------------------------
pub type srp_symmetry = i32;
pub const SRP_SYMMETRY_NONE: srp_symmetry = 0;
pub const SRP_SYMMETRY_DISCRETE: srp_symmetry = 1;
pub const SRP_SYMMETRY_CONTINUOUS: srp_symmetry = 2;
pub type srp_support = i32;
pub const SRP_SUPPORT_NONE: srp_support = 0;
pub const SRP_SUPPORT_ON: srp_support = 1;
pub const SRP_SUPPORT_IN: srp_support = 2;

// ---- Rendering ----------------------------------------------------------------------------------
pub type srp_render_backend = i32;
pub const SRP_RENDER_CPU: srp_render_backend = 0;
pub const SRP_RENDER_OSMESA: srp_render_backend = 1;

// ---- Scene graphs -------------------------------------------------------------------------------
pub type srp_node_kind = i32;
pub const SRP_NODE_TABLE: srp_node_kind = 0;
pub const SRP_NODE_OBJECT: srp_node_kind = 1;
pub const SRP_NODE_VIRTUAL: srp_node_kind = 2;
pub type srp_relation = i32;
pub const SRP_REL_NONE: srp_relation = 0;
pub const SRP_REL_ON: srp_relation = 1;
pub const SRP_REL_IN: srp_relation = 2;
pub const SRP_REL_HAS: srp_relation = 3;
pub const SRP_REL_IN_REGION: srp_relation = 4;
pub const SRP_REL_NEAR: srp_relation = 5;
pub const SRP_REL_HOLDING: srp_relation = 6;

// ---- Robots -------------------------------------------------------------------------------------
pub type srp_joint_type = i32;
pub const SRP_JOINT_REVOLUTE: srp_joint_type = 0;
pub const SRP_JOINT_CONTINUOUS: srp_joint_type = 1;
pub const SRP_JOINT_PRISMATIC: srp_joint_type = 2;

// ---- Planning -----------------------------------------------------------------------------------
pub type srp_planner = i32;
pub const SRP_PLANNER_BFS: srp_planner = 0;
pub const SRP_PLANNER_ASTAR: srp_planner = 1;
pub const SRP_PLANNER_GBFS: srp_planner = 2;
pub const SRP_PLANNER_LAZY: srp_planner = 3;
pub type srp_goal_kind = i32;
pub const SRP_GOAL_ON: srp_goal_kind = 0;
pub const SRP_GOAL_IN: srp_goal_kind = 1;
pub const SRP_GOAL_ON_TABLE: srp_goal_kind = 2;
pub const SRP_GOAL_NEAR: srp_goal_kind = 3;
pub type srp_segment_kind = i32;
pub const SRP_SEGMENT_TRANSIT: srp_segment_kind = 0;
pub const SRP_SEGMENT_APPROACH: srp_segment_kind = 1;
pub const SRP_SEGMENT_LIFT: srp_segment_kind = 2;
pub const SRP_SEGMENT_DESCEND: srp_segment_kind = 3;
pub const SRP_SEGMENT_RETREAT: srp_segment_kind = 4;
pub const SRP_SEGMENT_HOME: srp_segment_kind = 5;
pub type srp_gripper_command = i32;
pub const SRP_GRIPPER_KEEP: srp_gripper_command = 0;
pub const SRP_GRIPPER_CLOSE: srp_gripper_command = 1;
pub const SRP_GRIPPER_OPEN: srp_gripper_command = 2;

// ---- Perception ---------------------------------------------------------------------------------
pub type srp_pose_mode = i32;
pub const SRP_MODE_6DOF: srp_pose_mode = 0;
pub const SRP_MODE_3DOF: srp_pose_mode = 1;
pub const SRP_MODE_UPRIGHT: srp_pose_mode = 2;
pub const SRP_DETECTOR_LINEMOD: i32 = 0;
pub const SRP_DETECTOR_SEGMENT: i32 = 1;
pub type srp_progress_fn = Option<unsafe extern "C" fn(progress: *const srp_progress, user: *mut c_void) -> c_int>;

// ---- Opaque handles -----------------------------------------------------------------------------
macro_rules! opaque {
    ($($name:ident),* $(,)?) => {$(
        /// Opaque handle (only ever used behind a pointer).
        #[repr(C)]
        pub struct $name {
            _private: [u8; 0],
            _not_send_sync: core::marker::PhantomData<(*mut u8, core::marker::PhantomPinned)>,
        }
    )*};
}
opaque!(
    srp_catalog,
    srp_scene,
    srp_scene_graph,
    srp_domain,
    srp_task_plan,
    srp_goal,
    srp_problem,
    srp_robot,
    srp_execution_report,
    srp_sim_robot,
    srp_detector,
    srp_detections
);

// ---- Structs: fields exactly as in the header ---------------------------------------------------
macro_rules! c_structs {
    ($($(#[$m:meta])* pub struct $name:ident { $(pub $f:ident: $t:ty,)* })*) => {$(
        $(#[$m])*
        #[repr(C)]
        #[derive(Debug, Clone, Copy)]
        pub struct $name { $(pub $f: $t,)* }
        impl Default for $name {
            /// All zeros (null pointers, no callbacks): the state the header's init functions
            /// start from. Options structs still need their `srp_X_options_init`.
            fn default() -> Self {
                // SAFETY: every field is an integer, float, raw pointer, Option<fn> or a struct
                // of those, for which all-zero bytes are a valid value.
                unsafe { core::mem::zeroed() }
            }
        }
    )*};
}

c_structs! {
    pub struct srp_pose { pub p: [f64; 3], pub q: [f64; 4], }
    pub struct srp_intrinsics {
        pub fx: f64, pub fy: f64, pub cx: f64, pub cy: f64, pub width: i32, pub height: i32,
    }
    pub struct srp_depth_view {
        pub data: *const c_void, pub width: i32, pub height: i32, pub stride_bytes: i32,
        pub format: srp_depth_format, pub depth_scale: f64,
    }
    pub struct srp_image_view {
        pub data: *const u8, pub width: i32, pub height: i32, pub stride_bytes: i32,
        pub format: srp_pixel_format,
    }
    pub struct srp_frame {
        pub struct_size: u32, pub intrinsics: srp_intrinsics, pub depth: srp_depth_view,
        pub color: srp_image_view, pub has_camera_from_table: i32, pub camera_from_table: srp_pose,
    }
    pub struct srp_catalog_options { pub struct_size: u32, pub lod_triangles: [i32; 4], }
    pub struct srp_object_info {
        pub struct_size: u32, pub id: i32, pub name: *const c_char, pub mesh_path: *const c_char,
        pub unit_scale: f64, pub symmetry: srp_symmetry, pub symmetry_axis: [f64; 3],
        pub num_symmetries: i32, pub support: srp_support, pub num_vertices: i32,
        pub num_triangles: i32, pub bbox_min: [f64; 3], pub bbox_max: [f64; 3],
        pub diameter: f64, pub num_grasps: i32, pub has_proximity_region: i32, pub num_lods: i32,
        pub symmetry_axis_point: [f64; 3],
    }
    pub struct srp_placement { pub object_id: i32, pub camera_from_object: srp_pose, }
    pub struct srp_render_options {
        pub struct_size: u32, pub backend: srp_render_backend, pub roi_x: i32, pub roi_y: i32,
        pub roi_width: i32, pub roi_height: i32, pub out_width: i32, pub out_height: i32,
        pub lod: i32, pub threads: i32,
    }
    pub struct srp_render_output {
        pub depth: *mut f32, pub depth_capacity: usize, pub labels: *mut i32,
        pub labels_capacity: usize, pub background_depth: *const f32,
        pub background_labels: *const i32,
    }
    pub struct srp_object_pose {
        pub object_id: i32, pub camera_from_object: srp_pose, pub score: f64,
    }
    pub struct srp_scene_graph_options {
        pub struct_size: u32, pub contact_tolerance: f64, pub table_tolerance: f64,
        pub axis_tolerance: f64, pub footprint_band: f64, pub lod: i32, pub near_enabled: i32,
        pub near_use_regions: i32, pub near_factor: f64, pub near_pairs: *const i32,
        pub num_near_pairs: i32,
    }
    pub struct srp_graph_node {
        pub struct_size: u32, pub kind: srp_node_kind, pub scene_index: i32, pub object_id: i32,
        pub name: *const c_char, pub parent: i32, pub child: i32, pub clear: i32,
        pub supported: i32, pub centroid: [f64; 3],
    }
    pub struct srp_graph_edge {
        pub relation: srp_relation, pub from: i32, pub to: i32, pub contact_distance: f64,
    }
    pub struct srp_robot_info {
        pub struct_size: u32,
        pub name: *const c_char,
        pub dof: i32,
        pub min_opening: f64,
        pub max_opening: f64,
        pub table_from_base: srp_pose,
        pub has_camera: i32,
    }
    pub struct srp_joint_info {
        pub struct_size: u32,
        pub name: *const c_char,
        pub r#type: srp_joint_type,
        pub lower: f64,
        pub upper: f64,
        pub max_velocity: f64,
        pub max_acceleration: f64,
        pub home: f64,
    }
    pub struct srp_plan_options {
        pub struct_size: u32, pub planner: srp_planner, pub max_nodes: i64,
        pub time_limit_s: f64, pub table_goals: i32, pub graph: *const srp_scene_graph_options,
        pub goal_near_pairs: *const i32, pub num_goal_near_pairs: i32,
        pub robot: *const srp_robot,
        pub use_table_from_base: i32,
        pub table_from_base: srp_pose,
        pub table_size_x: f64,
        pub table_size_y: f64,
        pub velocity_scale: f64,
        pub motion_time_limit_s: f64,
        pub motion_seed: u64,
        pub max_replans: i32,
        pub max_state_bytes: i64,
    }
    pub struct srp_plan_action {
        pub struct_size: u32, pub name: *const c_char, pub text: *const c_char,
        pub num_args: i32, pub relation: srp_relation, pub object_id: i32,
        pub object_index: i32, pub target_is_table: i32, pub target_id: i32,
        pub target_index: i32, pub near_parent_id: i32, pub near_parent_index: i32,
        pub establishes_goal: i32, pub establishes: *const c_char,
    }
    pub struct srp_plan_stats {
        pub struct_size: u32, pub expanded: i64, pub generated: i64, pub seconds: f64,
        pub ground_actions: i64, pub ground_facts: i64,
        pub plan_cost: i64, pub state_bytes: i64,
    }
    pub struct srp_goal_relation {
        pub kind: srp_goal_kind, pub child_id: i32, pub parent_id: i32,
    }
    pub struct srp_action_motion {
        pub struct_size: u32,
        pub pick: i32,
        pub object_index: i32,
        pub object_from_tcp: srp_pose,
        pub grasp_index: i32,
        pub table_from_object: srp_pose,
        pub num_segments: i32,
        pub duration_s: f64,
        pub planning_s: f64,
    }
    pub struct srp_motion_segment {
        pub struct_size: u32,
        pub kind: srp_segment_kind,
        pub gripper_after: srp_gripper_command,
        pub num_points: i32,
        pub dof: i32,
        pub duration_s: f64,
        pub smoothed: i32,
    }
    pub struct srp_detection {
        pub x: f64, pub y: f64, pub width: f64, pub height: f64, pub label: i32, pub score: f64,
        pub num_scores: i32, pub class_ids: *const i32, pub class_scores: *const f64,
    }
    pub struct srp_progress { pub struct_size: u32, pub fraction: f64, }
    pub struct srp_estimate_options {
        pub struct_size: u32, pub mode: srp_pose_mode, pub particles: i32, pub iterations: i32,
        pub lambda: f64, pub truncation: f64, pub seed: u64, pub threads: i32,
        pub time_budget_s: f64, pub timeout_returns_best: i32, pub max_hypotheses: i32,
        pub progress: srp_progress_fn, pub progress_user: *mut c_void,
        pub renderer: srp_render_backend, pub full_frame: i32,
        pub turn_check: i32, pub table_support: i32, pub min_box_span: f64,
        pub refine_sweeps: i32, pub label_top_k: i32,
    }
    pub struct srp_estimate_info {
        pub struct_size: u32, pub num_hypotheses: i32, pub best_hypothesis: i32,
        pub num_candidates: i32, pub filters_run: i32, pub timed_out: i32, pub seconds: f64,
    }
    pub struct srp_detector_options {
        pub struct_size: u32, pub view_points: i32, pub in_plane_steps: i32,
        pub min_distance: f64, pub max_distance: f64, pub num_distances: i32,
        pub match_threshold: f64, pub nms_iou: f64, pub max_detections: i32, pub threads: i32,
        pub progress: srp_progress_fn, pub progress_user: *mut c_void,
    }
    pub struct srp_detector_info {
        pub struct_size: u32, pub num_classes: i32, pub num_templates: i32, pub from_cache: i32,
        pub build_seconds: f64, pub kind: i32,
    }
    pub struct srp_segment_options {
        pub struct_size: u32, pub min_height: f64, pub depth_jump: f64, pub min_depth_jump: f64,
        pub concave_angle_deg: f64, pub normal_step: i32, pub min_pixels: i32, pub max_size_factor: f64,
        pub top_k: i32, pub min_label_score: f64, pub max_proposals: i32, pub seed: u64,
    }
    pub struct srp_dropped_proposal {
        pub struct_size: u32, pub x: f64, pub y: f64, pub width: f64, pub height: f64,
        pub reason: *const c_char,
    }
    pub struct srp_execution_step {
        pub struct_size: u32,
        pub index: i32,
        pub action: *const c_char,
        pub success: i32,
        pub message: *const c_char,
        pub observed: *const c_char,
        pub seconds: f64,
    }
    pub struct srp_controller {
        pub struct_size: u32,
        pub user: *mut c_void,
        pub execute_trajectory: Option<
            unsafe extern "C" fn(
                user: *mut c_void,
                num_points: i32,
                dof: i32,
                times: *const f64,
                positions: *const f64,
                velocities: *const f64,
            ) -> i32,
        >,
        pub set_gripper: Option<unsafe extern "C" fn(user: *mut c_void, opening: f64, close: i32) -> i32>,
        pub joint_state: Option<unsafe extern "C" fn(user: *mut c_void, q: *mut f64, dof: i32) -> i32>,
        pub observe: Option<unsafe extern "C" fn(user: *mut c_void, out: *mut srp_frame) -> i32>,
        pub report: Option<unsafe extern "C" fn(user: *mut c_void, step: *const srp_execution_step) -> i32>,
    }
    pub struct srp_execute_options {
        pub struct_size: u32,
        pub max_replans: i32,
        pub perceive: i32,
        pub particles: i32,
        pub iterations: i32,
        pub threads: i32,
        pub confirm_distance: f64,
    }
    pub struct srp_execution_summary {
        pub struct_size: u32,
        pub success: i32,
        pub cancelled: i32,
        pub replans: i32,
        pub num_steps: i32,
        pub final_observed: i32,
        pub seconds: f64,
        pub message: *const c_char,
    }
    pub struct srp_sim_options {
        pub struct_size: u32,
        pub seed: u64,
        pub sensor_noise: i32,
        pub fail_trajectory: i32,
        pub table_size_x: f64,
        pub table_size_y: f64,
    }
}

// ---- Functions, in header order -----------------------------------------------------------------
extern "C" {
    pub fn srp_version() -> u32;
    pub fn srp_version_string() -> *const c_char;
    pub fn srp_status_str(status: srp_status) -> *const c_char;
    pub fn srp_last_error() -> *const c_char;
    pub fn srp_clear_error();
    pub fn srp_set_log_callback(fn_: srp_log_fn, user: *mut c_void, min_level: srp_log_level) -> srp_status;

    pub fn srp_frame_init(frame: *mut srp_frame);
    pub fn srp_frame_validate(frame: *const srp_frame) -> srp_status;

    pub fn srp_catalog_options_init(options: *mut srp_catalog_options);
    pub fn srp_catalog_load(
        path: *const c_char,
        options: *const srp_catalog_options,
        out: *mut *mut srp_catalog,
    ) -> srp_status;
    pub fn srp_catalog_destroy(catalog: *mut srp_catalog);
    pub fn srp_tableware_write(directory: *const c_char, out: *mut *mut srp_catalog) -> srp_status;
    pub fn srp_catalog_count(catalog: *const srp_catalog, out_count: *mut i32) -> srp_status;
    pub fn srp_catalog_find(catalog: *const srp_catalog, object_id: i32, out_index: *mut i32) -> srp_status;
    pub fn srp_catalog_object_info(catalog: *const srp_catalog, index: i32, out: *mut srp_object_info) -> srp_status;
    pub fn srp_catalog_grasp(
        catalog: *const srp_catalog,
        index: i32,
        grasp_index: i32,
        out: *mut srp_pose,
    ) -> srp_status;
    pub fn srp_catalog_symmetry(
        catalog: *const srp_catalog,
        index: i32,
        symmetry_index: i32,
        out: *mut srp_pose,
    ) -> srp_status;

    pub fn srp_render_options_init(options: *mut srp_render_options);
    pub fn srp_render(
        catalog: *const srp_catalog,
        intrinsics: *const srp_intrinsics,
        placements: *const srp_placement,
        count: usize,
        options: *const srp_render_options,
        output: *const srp_render_output,
    ) -> srp_status;

    pub fn srp_scene_create(
        intrinsics: *const srp_intrinsics,
        camera_from_table: *const srp_pose,
        objects: *const srp_object_pose,
        count: usize,
        out: *mut *mut srp_scene,
    ) -> srp_status;
    pub fn srp_scene_load_json(path: *const c_char, out: *mut *mut srp_scene) -> srp_status;
    pub fn srp_scene_destroy(scene: *mut srp_scene);
    pub fn srp_scene_count(scene: *const srp_scene, out_count: *mut i32) -> srp_status;
    pub fn srp_scene_get(scene: *const srp_scene, index: i32, out: *mut srp_object_pose) -> srp_status;
    pub fn srp_scene_camera_from_table(scene: *const srp_scene, out: *mut srp_pose) -> srp_status;
    pub fn srp_scene_intrinsics(scene: *const srp_scene, out: *mut srp_intrinsics) -> srp_status;
    pub fn srp_scene_to_json(
        scene: *const srp_scene,
        buf: *mut c_char,
        capacity: usize,
        needed: *mut usize,
    ) -> srp_status;
    pub fn srp_scene_save_json(scene: *const srp_scene, path: *const c_char) -> srp_status;

    pub fn srp_scene_graph_options_init(options: *mut srp_scene_graph_options);
    pub fn srp_scene_graph_build(
        catalog: *const srp_catalog,
        scene: *const srp_scene,
        options: *const srp_scene_graph_options,
        out: *mut *mut srp_scene_graph,
    ) -> srp_status;
    pub fn srp_scene_graph_destroy(graph: *mut srp_scene_graph);
    pub fn srp_scene_graph_node_count(graph: *const srp_scene_graph, out_count: *mut i32) -> srp_status;
    pub fn srp_scene_graph_node(graph: *const srp_scene_graph, index: i32, out: *mut srp_graph_node) -> srp_status;
    pub fn srp_scene_graph_edge_count(graph: *const srp_scene_graph, out_count: *mut i32) -> srp_status;
    pub fn srp_scene_graph_edge(graph: *const srp_scene_graph, index: i32, out: *mut srp_graph_edge) -> srp_status;
    pub fn srp_scene_graph_to_json(
        graph: *const srp_scene_graph,
        buf: *mut c_char,
        capacity: usize,
        needed: *mut usize,
    ) -> srp_status;
    pub fn srp_scene_graph_to_dot(
        graph: *const srp_scene_graph,
        buf: *mut c_char,
        capacity: usize,
        needed: *mut usize,
    ) -> srp_status;

    pub fn srp_domain_load(path: *const c_char, out: *mut *mut srp_domain) -> srp_status;
    pub fn srp_domain_default(out: *mut *mut srp_domain) -> srp_status;
    pub fn srp_domain_destroy(domain: *mut srp_domain);
    pub fn srp_domain_to_pddl(
        domain: *const srp_domain,
        buf: *mut c_char,
        capacity: usize,
        needed: *mut usize,
    ) -> srp_status;

    pub fn srp_robot_load(config_path: *const c_char, out: *mut *mut srp_robot) -> srp_status;
    pub fn srp_robot_destroy(robot: *mut srp_robot);
    pub fn srp_robot_get_info(robot: *const srp_robot, out: *mut srp_robot_info) -> srp_status;
    pub fn srp_robot_joint(robot: *const srp_robot, index: i32, out: *mut srp_joint_info) -> srp_status;
    pub fn srp_robot_fk(
        robot: *const srp_robot,
        q: *const f64,
        num_joints: i32,
        out_base_from_tcp: *mut srp_pose,
    ) -> srp_status;
    pub fn srp_robot_ik(
        robot: *const srp_robot,
        base_from_tcp: *const srp_pose,
        seed: *const f64,
        num_joints: i32,
        out_q: *mut f64,
    ) -> srp_status;
    pub fn srp_robot_camera_pose(
        robot: *const srp_robot,
        q: *const f64,
        num_joints: i32,
        out_base_from_camera: *mut srp_pose,
    ) -> srp_status;

    pub fn srp_plan_options_init(options: *mut srp_plan_options);
    pub fn srp_plan(
        catalog: *const srp_catalog,
        initial: *const srp_scene,
        goal: *const srp_scene,
        domain: *const srp_domain,
        options: *const srp_plan_options,
        out: *mut *mut srp_task_plan,
    ) -> srp_status;
    pub fn srp_task_plan_destroy(plan: *mut srp_task_plan);
    pub fn srp_task_plan_action_count(plan: *const srp_task_plan, out_count: *mut i32) -> srp_status;
    pub fn srp_task_plan_action(plan: *const srp_task_plan, index: i32, out: *mut srp_plan_action) -> srp_status;
    pub fn srp_task_plan_action_arg(
        plan: *const srp_task_plan,
        index: i32,
        arg_index: i32,
        out_name: *mut *const c_char,
        out_object_id: *mut i32,
    ) -> srp_status;
    pub fn srp_task_plan_stats(plan: *const srp_task_plan, out: *mut srp_plan_stats) -> srp_status;
    pub fn srp_task_plan_problem_pddl(
        plan: *const srp_task_plan,
        buf: *mut c_char,
        capacity: usize,
        needed: *mut usize,
    ) -> srp_status;
    pub fn srp_task_plan_write_pddl(plan: *const srp_task_plan, directory: *const c_char) -> srp_status;
    pub fn srp_task_plan_motion(plan: *const srp_task_plan, action: i32, out: *mut srp_action_motion) -> srp_status;
    pub fn srp_task_plan_segment(
        plan: *const srp_task_plan,
        action: i32,
        segment: i32,
        out: *mut srp_motion_segment,
    ) -> srp_status;
    pub fn srp_task_plan_segment_points(
        plan: *const srp_task_plan,
        action: i32,
        segment: i32,
        times: *mut f64,
        positions: *mut f64,
        velocities: *mut f64,
        capacity_points: i32,
    ) -> srp_status;
    pub fn srp_task_plan_replans(plan: *const srp_task_plan, out: *mut i32) -> srp_status;

    pub fn srp_goal_create(
        relations: *const srp_goal_relation,
        num_relations: i32,
        out: *mut *mut srp_goal,
    ) -> srp_status;
    pub fn srp_goal_parse(catalog: *const srp_catalog, text: *const c_char, out: *mut *mut srp_goal) -> srp_status;
    pub fn srp_goal_destroy(goal: *mut srp_goal);
    pub fn srp_goal_relation_count(goal: *const srp_goal, out_count: *mut i32) -> srp_status;
    pub fn srp_goal_relation_at(goal: *const srp_goal, index: i32, out: *mut srp_goal_relation) -> srp_status;
    pub fn srp_plan_goal(
        catalog: *const srp_catalog,
        initial: *const srp_scene,
        goal: *const srp_goal,
        domain: *const srp_domain,
        options: *const srp_plan_options,
        out: *mut *mut srp_task_plan,
    ) -> srp_status;
    pub fn srp_problem_load(domain: *const srp_domain, path: *const c_char, out: *mut *mut srp_problem) -> srp_status;
    pub fn srp_problem_parse(domain: *const srp_domain, text: *const c_char, out: *mut *mut srp_problem) -> srp_status;
    pub fn srp_problem_destroy(problem: *mut srp_problem);
    pub fn srp_plan_pddl(
        domain: *const srp_domain,
        problem: *const srp_problem,
        options: *const srp_plan_options,
        out: *mut *mut srp_task_plan,
    ) -> srp_status;

    pub fn srp_estimate_options_init(options: *mut srp_estimate_options);
    pub fn srp_estimate(
        catalog: *const srp_catalog,
        frame: *const srp_frame,
        detections: *const srp_detection,
        num_detections: usize,
        num_objects: i32,
        options: *const srp_estimate_options,
        out: *mut *mut srp_scene,
    ) -> srp_status;
    pub fn srp_scene_estimate_info(scene: *const srp_scene, out: *mut srp_estimate_info) -> srp_status;
    pub fn srp_scene_hypothesis_log_likelihood(scene: *const srp_scene, index: i32, out: *mut f64) -> srp_status;

    pub fn srp_detector_options_init(options: *mut srp_detector_options);
    pub fn srp_detector_create_linemod(
        catalog: *const srp_catalog,
        intrinsics: *const srp_intrinsics,
        options: *const srp_detector_options,
        cache_path: *const c_char,
        out: *mut *mut srp_detector,
    ) -> srp_status;
    pub fn srp_detector_destroy(detector: *mut srp_detector);
    pub fn srp_detector_get_info(detector: *const srp_detector, out: *mut srp_detector_info) -> srp_status;
    pub fn srp_detect(
        detector: *const srp_detector,
        catalog: *const srp_catalog,
        frame: *const srp_frame,
        out: *mut *mut srp_detections,
    ) -> srp_status;
    pub fn srp_detections_get(
        detections: *const srp_detections,
        out_array: *mut *const srp_detection,
        out_count: *mut usize,
    ) -> srp_status;
    pub fn srp_detections_destroy(detections: *mut srp_detections);
    pub fn srp_scene_settle(
        catalog: *const srp_catalog,
        scene: *const srp_scene,
        known_ids: *const i32,
        num_known: usize,
        out: *mut *mut srp_scene,
    ) -> srp_status;
    pub fn srp_segment_options_init(options: *mut srp_segment_options);
    pub fn srp_detector_create_segment(
        catalog: *const srp_catalog,
        options: *const srp_segment_options,
        out: *mut *mut srp_detector,
    ) -> srp_status;
    pub fn srp_detections_dropped_count(detections: *const srp_detections, out_count: *mut usize) -> srp_status;
    pub fn srp_detections_get_dropped(
        detections: *const srp_detections,
        index: usize,
        out: *mut srp_dropped_proposal,
    ) -> srp_status;

    pub fn srp_controller_init(controller: *mut srp_controller);
    pub fn srp_execute_options_init(options: *mut srp_execute_options);
    pub fn srp_execute(
        catalog: *const srp_catalog,
        robot: *const srp_robot,
        plan: *const srp_task_plan,
        controller: *const srp_controller,
        options: *const srp_execute_options,
        out: *mut *mut srp_execution_report,
    ) -> srp_status;
    pub fn srp_execution_report_destroy(report: *mut srp_execution_report);
    pub fn srp_execution_report_summary(
        report: *const srp_execution_report,
        out: *mut srp_execution_summary,
    ) -> srp_status;
    pub fn srp_execution_report_step(
        report: *const srp_execution_report,
        index: i32,
        out: *mut srp_execution_step,
    ) -> srp_status;
    pub fn srp_execution_report_scene(report: *const srp_execution_report, out: *mut *mut srp_scene) -> srp_status;
    pub fn srp_sim_options_init(options: *mut srp_sim_options);
    pub fn srp_sim_robot_create(
        catalog: *const srp_catalog,
        robot: *const srp_robot,
        truth: *const srp_scene,
        options: *const srp_sim_options,
        out: *mut *mut srp_sim_robot,
    ) -> srp_status;
    pub fn srp_sim_robot_destroy(sim: *mut srp_sim_robot);
    pub fn srp_sim_robot_controller(sim: *mut srp_sim_robot, out: *mut srp_controller) -> srp_status;
    pub fn srp_sim_robot_scene(sim: *const srp_sim_robot, out: *mut *mut srp_scene) -> srp_status;
}

/// Layout tests generated by build.rs from the C compiler's sizeof/alignof/offsetof of every
/// struct in the header: a Rust field missing here fails to compile, a wrong type or order fails.
#[cfg(test)]
mod layout {
    include!(concat!(env!("OUT_DIR"), "/layout_tests.rs"));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runtime_version_matches_header() {
        assert_eq!(unsafe { srp_version() } / 10000, SRP_VERSION_MAJOR);
    }

    #[test]
    fn options_init_sets_struct_size() {
        let mut o = srp_estimate_options::default();
        unsafe { srp_estimate_options_init(&mut o) };
        assert_eq!(o.struct_size as usize, core::mem::size_of::<srp_estimate_options>());
        assert!(o.progress.is_none());
    }
}
