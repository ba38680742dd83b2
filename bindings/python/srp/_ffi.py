"""Raw ctypes declarations of include/srp/srp.h: constants, structs and the function table.

This module mirrors the header one to one and imports nothing but ctypes, so that
scripts/check_bindings.py can load it without numpy or libsrp.so. Adding a header function is one
line in FUNCTIONS (in header order); adding a struct field is one line in its _fields_ (appended,
as the header only ever appends). The drift check fails when this file and the header disagree.
"""
from ctypes import (CFUNCTYPE, POINTER, Structure, c_char_p, c_double, c_float, c_int, c_int32,
                    c_int64, c_size_t, c_uint8, c_uint32, c_uint64, c_void_p)

# ---- Constants (#define SRP_* in the header) -----------------------------------------------------
SRP_VERSION_MAJOR = 0
SRP_VERSION_MINOR = 1
SRP_VERSION_PATCH = 0
SRP_VERSION_NUMBER = SRP_VERSION_MAJOR * 10000 + SRP_VERSION_MINOR * 100 + SRP_VERSION_PATCH

SRP_OK = 0
SRP_E_INVALID_ARG = -1
SRP_E_NOT_FOUND = -2
SRP_E_IO = -3
SRP_E_FORMAT = -4
SRP_E_BUFFER_TOO_SMALL = -5
SRP_E_NO_SOLUTION = -6
SRP_E_TIMEOUT = -7
SRP_E_CANCELLED = -8
SRP_E_BACKEND = -9
SRP_E_INTERNAL = -10

SRP_LOG_DEBUG = 0
SRP_LOG_INFO = 1
SRP_LOG_WARN = 2
SRP_LOG_ERROR = 3
SRP_LOG_OFF = 4

SRP_DEPTH_U16 = 0
SRP_DEPTH_F32 = 1
SRP_PIXEL_RGB8 = 0
SRP_PIXEL_BGR8 = 1

SRP_SYMMETRY_NONE = 0
SRP_SYMMETRY_DISCRETE = 1
SRP_SYMMETRY_CONTINUOUS = 2
SRP_SUPPORT_NONE = 0
SRP_SUPPORT_ON = 1
SRP_SUPPORT_IN = 2

SRP_RENDER_CPU = 0
SRP_RENDER_OSMESA = 1

SRP_NODE_TABLE = 0
SRP_NODE_OBJECT = 1
SRP_NODE_VIRTUAL = 2
SRP_REL_NONE = 0
SRP_REL_ON = 1
SRP_REL_IN = 2
SRP_REL_HAS = 3
SRP_REL_IN_REGION = 4
SRP_REL_NEAR = 5
SRP_REL_HOLDING = 6

SRP_JOINT_REVOLUTE = 0
SRP_JOINT_CONTINUOUS = 1
SRP_JOINT_PRISMATIC = 2

SRP_SEGMENT_TRANSIT = 0
SRP_SEGMENT_APPROACH = 1
SRP_SEGMENT_LIFT = 2
SRP_SEGMENT_DESCEND = 3
SRP_SEGMENT_RETREAT = 4
SRP_SEGMENT_HOME = 5
SRP_GRIPPER_KEEP = 0
SRP_GRIPPER_CLOSE = 1
SRP_GRIPPER_OPEN = 2

SRP_PLANNER_BFS = 0
SRP_PLANNER_ASTAR = 1
SRP_PLANNER_GBFS = 2
SRP_PLANNER_LAZY = 3
SRP_GOAL_ON = 0
SRP_GOAL_IN = 1
SRP_GOAL_ON_TABLE = 2
SRP_GOAL_NEAR = 3

SRP_MODE_6DOF = 0
SRP_MODE_3DOF = 1
SRP_MODE_UPRIGHT = 2

SRP_DETECTOR_LINEMOD = 0
SRP_DETECTOR_SEGMENT = 1

# ---- Scalar typedefs ----------------------------------------------------------------------------
srp_status = c_int32
srp_log_level = c_int32
srp_depth_format = c_int32
srp_pixel_format = c_int32
srp_symmetry = c_int32
srp_support = c_int32
srp_render_backend = c_int32
srp_node_kind = c_int32
srp_relation = c_int32
srp_joint_type = c_int32
srp_planner = c_int32
srp_goal_kind = c_int32
srp_segment_kind = c_int32
srp_gripper_command = c_int32
srp_pose_mode = c_int32


# ---- Opaque handles -----------------------------------------------------------------------------
class srp_catalog(Structure):
    """Opaque."""


class srp_scene(Structure):
    """Opaque."""


class srp_detector(Structure):
    """Opaque."""


class srp_detections(Structure):
    """Opaque."""


class srp_scene_graph(Structure):
    """Opaque."""


class srp_domain(Structure):
    """Opaque."""


class srp_task_plan(Structure):
    """Opaque."""


class srp_goal(Structure):
    """Opaque."""


class srp_problem(Structure):
    """Opaque."""


class srp_robot(Structure):
    """Opaque."""


class srp_execution_report(Structure):
    """Opaque."""


class srp_sim_robot(Structure):
    """Opaque."""


# ---- Structs (field names, order and types exactly as in the header) ----------------------------
class srp_pose(Structure):
    _fields_ = [("p", c_double * 3), ("q", c_double * 4)]


class srp_intrinsics(Structure):
    _fields_ = [("fx", c_double), ("fy", c_double), ("cx", c_double), ("cy", c_double),
                ("width", c_int32), ("height", c_int32)]


class srp_depth_view(Structure):
    _fields_ = [("data", c_void_p), ("width", c_int32), ("height", c_int32),
                ("stride_bytes", c_int32), ("format", srp_depth_format), ("depth_scale", c_double)]


class srp_image_view(Structure):
    _fields_ = [("data", POINTER(c_uint8)), ("width", c_int32), ("height", c_int32),
                ("stride_bytes", c_int32), ("format", srp_pixel_format)]


class srp_frame(Structure):
    _fields_ = [("struct_size", c_uint32), ("intrinsics", srp_intrinsics), ("depth", srp_depth_view),
                ("color", srp_image_view), ("has_camera_from_table", c_int32),
                ("camera_from_table", srp_pose)]


class srp_catalog_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("lod_triangles", c_int32 * 4)]


class srp_object_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("id", c_int32), ("name", c_char_p),
                ("mesh_path", c_char_p), ("unit_scale", c_double), ("symmetry", srp_symmetry),
                ("symmetry_axis", c_double * 3), ("num_symmetries", c_int32),
                ("support", srp_support), ("num_vertices", c_int32), ("num_triangles", c_int32),
                ("bbox_min", c_double * 3), ("bbox_max", c_double * 3), ("diameter", c_double),
                ("num_grasps", c_int32), ("has_proximity_region", c_int32), ("num_lods", c_int32),
                ("symmetry_axis_point", c_double * 3)]


class srp_placement(Structure):
    _fields_ = [("object_id", c_int32), ("camera_from_object", srp_pose)]


class srp_render_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("backend", srp_render_backend), ("roi_x", c_int32),
                ("roi_y", c_int32), ("roi_width", c_int32), ("roi_height", c_int32),
                ("out_width", c_int32), ("out_height", c_int32), ("lod", c_int32),
                ("threads", c_int32)]


class srp_render_output(Structure):
    _fields_ = [("depth", POINTER(c_float)), ("depth_capacity", c_size_t),
                ("labels", POINTER(c_int32)), ("labels_capacity", c_size_t),
                ("background_depth", POINTER(c_float)), ("background_labels", POINTER(c_int32))]


class srp_object_pose(Structure):
    _fields_ = [("object_id", c_int32), ("camera_from_object", srp_pose), ("score", c_double)]


class srp_scene_graph_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("contact_tolerance", c_double),
                ("table_tolerance", c_double), ("axis_tolerance", c_double),
                ("footprint_band", c_double), ("lod", c_int32), ("near_enabled", c_int32),
                ("near_use_regions", c_int32), ("near_factor", c_double),
                ("near_pairs", POINTER(c_int32)), ("num_near_pairs", c_int32)]


class srp_graph_node(Structure):
    _fields_ = [("struct_size", c_uint32), ("kind", srp_node_kind), ("scene_index", c_int32),
                ("object_id", c_int32), ("name", c_char_p), ("parent", c_int32), ("child", c_int32),
                ("clear", c_int32), ("supported", c_int32), ("centroid", c_double * 3)]


class srp_graph_edge(Structure):
    _fields_ = [("relation", srp_relation), ("from", c_int32), ("to", c_int32),
                ("contact_distance", c_double)]


class srp_robot_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("name", c_char_p), ("dof", c_int32),
                ("min_opening", c_double), ("max_opening", c_double),
                ("table_from_base", srp_pose), ("has_camera", c_int32)]


class srp_joint_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("name", c_char_p), ("type", srp_joint_type),
                ("lower", c_double), ("upper", c_double), ("max_velocity", c_double),
                ("max_acceleration", c_double), ("home", c_double)]


class srp_plan_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("planner", srp_planner), ("max_nodes", c_int64),
                ("time_limit_s", c_double), ("table_goals", c_int32),
                ("graph", POINTER(srp_scene_graph_options)), ("goal_near_pairs", POINTER(c_int32)),
                ("num_goal_near_pairs", c_int32), ("robot", POINTER(srp_robot)),
                ("use_table_from_base", c_int32), ("table_from_base", srp_pose),
                ("table_size_x", c_double), ("table_size_y", c_double),
                ("velocity_scale", c_double), ("motion_time_limit_s", c_double),
                ("motion_seed", c_uint64), ("max_replans", c_int32),
                ("max_state_bytes", c_int64)]


class srp_plan_action(Structure):
    _fields_ = [("struct_size", c_uint32), ("name", c_char_p), ("text", c_char_p),
                ("num_args", c_int32), ("relation", srp_relation), ("object_id", c_int32),
                ("object_index", c_int32), ("target_is_table", c_int32), ("target_id", c_int32),
                ("target_index", c_int32), ("near_parent_id", c_int32),
                ("near_parent_index", c_int32), ("establishes_goal", c_int32),
                ("establishes", c_char_p)]


class srp_plan_stats(Structure):
    _fields_ = [("struct_size", c_uint32), ("expanded", c_int64), ("generated", c_int64),
                ("seconds", c_double), ("ground_actions", c_int64), ("ground_facts", c_int64),
                ("plan_cost", c_int64), ("state_bytes", c_int64)]


class srp_goal_relation(Structure):
    _fields_ = [("kind", srp_goal_kind), ("child_id", c_int32), ("parent_id", c_int32)]


class srp_action_motion(Structure):
    _fields_ = [("struct_size", c_uint32), ("pick", c_int32), ("object_index", c_int32),
                ("object_from_tcp", srp_pose), ("grasp_index", c_int32),
                ("table_from_object", srp_pose), ("num_segments", c_int32),
                ("duration_s", c_double), ("planning_s", c_double)]


class srp_motion_segment(Structure):
    _fields_ = [("struct_size", c_uint32), ("kind", srp_segment_kind),
                ("gripper_after", srp_gripper_command), ("num_points", c_int32), ("dof", c_int32),
                ("duration_s", c_double), ("smoothed", c_int32)]


class srp_detection(Structure):
    _fields_ = [("x", c_double), ("y", c_double), ("width", c_double), ("height", c_double),
                ("label", c_int32), ("score", c_double), ("num_scores", c_int32),
                ("class_ids", POINTER(c_int32)), ("class_scores", POINTER(c_double))]


class srp_progress(Structure):
    _fields_ = [("struct_size", c_uint32), ("fraction", c_double)]


# ---- Callback types -----------------------------------------------------------------------------
srp_log_fn = CFUNCTYPE(None, srp_log_level, c_char_p, c_void_p)
srp_progress_fn = CFUNCTYPE(c_int, POINTER(srp_progress), c_void_p)


class srp_estimate_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("mode", srp_pose_mode), ("particles", c_int32),
                ("iterations", c_int32), ("lambda", c_double), ("truncation", c_double),
                ("seed", c_uint64), ("threads", c_int32), ("time_budget_s", c_double),
                ("timeout_returns_best", c_int32), ("max_hypotheses", c_int32),
                ("progress", srp_progress_fn), ("progress_user", c_void_p),
                ("renderer", srp_render_backend), ("full_frame", c_int32),
                ("turn_check", c_int32), ("table_support", c_int32), ("min_box_span", c_double),
                ("refine_sweeps", c_int32), ("label_top_k", c_int32)]


class srp_estimate_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("num_hypotheses", c_int32),
                ("best_hypothesis", c_int32), ("num_candidates", c_int32),
                ("filters_run", c_int32), ("timed_out", c_int32), ("seconds", c_double)]


class srp_detector_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("view_points", c_int32), ("in_plane_steps", c_int32),
                ("min_distance", c_double), ("max_distance", c_double), ("num_distances", c_int32),
                ("match_threshold", c_double), ("nms_iou", c_double), ("max_detections", c_int32),
                ("threads", c_int32), ("progress", srp_progress_fn), ("progress_user", c_void_p)]


class srp_detector_info(Structure):
    _fields_ = [("struct_size", c_uint32), ("num_classes", c_int32), ("num_templates", c_int32),
                ("from_cache", c_int32), ("build_seconds", c_double), ("kind", c_int32)]


class srp_segment_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("min_height", c_double), ("depth_jump", c_double),
                ("min_depth_jump", c_double), ("concave_angle_deg", c_double), ("normal_step", c_int32),
                ("min_pixels", c_int32), ("max_size_factor", c_double), ("top_k", c_int32),
                ("min_label_score", c_double), ("max_proposals", c_int32), ("seed", c_uint64)]


class srp_dropped_proposal(Structure):
    _fields_ = [("struct_size", c_uint32), ("x", c_double), ("y", c_double), ("width", c_double),
                ("height", c_double), ("reason", c_char_p)]


class srp_execution_step(Structure):
    _fields_ = [("struct_size", c_uint32), ("index", c_int32), ("action", c_char_p),
                ("success", c_int32), ("message", c_char_p), ("observed", c_char_p),
                ("seconds", c_double)]


# The srp_controller callbacks (inline function pointers in the header).
execute_trajectory_fn = CFUNCTYPE(c_int32, c_void_p, c_int32, c_int32, POINTER(c_double),
                                  POINTER(c_double), POINTER(c_double))
set_gripper_fn = CFUNCTYPE(c_int32, c_void_p, c_double, c_int32)
joint_state_fn = CFUNCTYPE(c_int32, c_void_p, POINTER(c_double), c_int32)
observe_fn = CFUNCTYPE(c_int32, c_void_p, POINTER(srp_frame))
report_fn = CFUNCTYPE(c_int32, c_void_p, POINTER(srp_execution_step))


class srp_controller(Structure):
    _fields_ = [("struct_size", c_uint32), ("user", c_void_p),
                ("execute_trajectory", execute_trajectory_fn), ("set_gripper", set_gripper_fn),
                ("joint_state", joint_state_fn), ("observe", observe_fn), ("report", report_fn)]


class srp_execute_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("max_replans", c_int32), ("perceive", c_int32),
                ("particles", c_int32), ("iterations", c_int32), ("threads", c_int32),
                ("confirm_distance", c_double)]


class srp_execution_summary(Structure):
    _fields_ = [("struct_size", c_uint32), ("success", c_int32), ("cancelled", c_int32),
                ("replans", c_int32), ("num_steps", c_int32), ("final_observed", c_int32),
                ("seconds", c_double), ("message", c_char_p)]


class srp_sim_options(Structure):
    _fields_ = [("struct_size", c_uint32), ("seed", c_uint64), ("sensor_noise", c_int32),
                ("fail_trajectory", c_int32), ("table_size_x", c_double), ("table_size_y", c_double)]


# ---- Functions: (name, restype, argtypes), in header order ---------------------------------------
P = POINTER
FUNCTIONS = [
    # versions, errors, logging
    ("srp_version", c_uint32, []),
    ("srp_version_string", c_char_p, []),
    ("srp_status_str", c_char_p, [srp_status]),
    ("srp_last_error", c_char_p, []),
    ("srp_clear_error", None, []),
    ("srp_set_log_callback", srp_status, [srp_log_fn, c_void_p, srp_log_level]),
    # frames
    ("srp_frame_init", None, [P(srp_frame)]),
    ("srp_frame_validate", srp_status, [P(srp_frame)]),
    # catalog
    ("srp_catalog_options_init", None, [P(srp_catalog_options)]),
    ("srp_catalog_load", srp_status, [c_char_p, P(srp_catalog_options), P(P(srp_catalog))]),
    ("srp_catalog_destroy", None, [P(srp_catalog)]),
    ("srp_tableware_write", srp_status, [c_char_p, P(P(srp_catalog))]),
    ("srp_catalog_count", srp_status, [P(srp_catalog), P(c_int32)]),
    ("srp_catalog_find", srp_status, [P(srp_catalog), c_int32, P(c_int32)]),
    ("srp_catalog_object_info", srp_status, [P(srp_catalog), c_int32, P(srp_object_info)]),
    ("srp_catalog_grasp", srp_status, [P(srp_catalog), c_int32, c_int32, P(srp_pose)]),
    ("srp_catalog_symmetry", srp_status, [P(srp_catalog), c_int32, c_int32, P(srp_pose)]),
    # rendering
    ("srp_render_options_init", None, [P(srp_render_options)]),
    ("srp_render", srp_status, [P(srp_catalog), P(srp_intrinsics), P(srp_placement), c_size_t,
                                P(srp_render_options), P(srp_render_output)]),
    # scenes
    ("srp_scene_create", srp_status, [P(srp_intrinsics), P(srp_pose), P(srp_object_pose),
                                      c_size_t, P(P(srp_scene))]),
    ("srp_scene_load_json", srp_status, [c_char_p, P(P(srp_scene))]),
    ("srp_scene_destroy", None, [P(srp_scene)]),
    ("srp_scene_count", srp_status, [P(srp_scene), P(c_int32)]),
    ("srp_scene_get", srp_status, [P(srp_scene), c_int32, P(srp_object_pose)]),
    ("srp_scene_camera_from_table", srp_status, [P(srp_scene), P(srp_pose)]),
    ("srp_scene_intrinsics", srp_status, [P(srp_scene), P(srp_intrinsics)]),
    ("srp_scene_to_json", srp_status, [P(srp_scene), c_char_p, c_size_t, P(c_size_t)]),
    ("srp_scene_save_json", srp_status, [P(srp_scene), c_char_p]),
    # scene graphs
    ("srp_scene_graph_options_init", None, [P(srp_scene_graph_options)]),
    ("srp_scene_graph_build", srp_status, [P(srp_catalog), P(srp_scene),
                                           P(srp_scene_graph_options), P(P(srp_scene_graph))]),
    ("srp_scene_graph_destroy", None, [P(srp_scene_graph)]),
    ("srp_scene_graph_node_count", srp_status, [P(srp_scene_graph), P(c_int32)]),
    ("srp_scene_graph_node", srp_status, [P(srp_scene_graph), c_int32, P(srp_graph_node)]),
    ("srp_scene_graph_edge_count", srp_status, [P(srp_scene_graph), P(c_int32)]),
    ("srp_scene_graph_edge", srp_status, [P(srp_scene_graph), c_int32, P(srp_graph_edge)]),
    ("srp_scene_graph_to_json", srp_status, [P(srp_scene_graph), c_char_p, c_size_t, P(c_size_t)]),
    ("srp_scene_graph_to_dot", srp_status, [P(srp_scene_graph), c_char_p, c_size_t, P(c_size_t)]),
    # PDDL domains
    ("srp_domain_load", srp_status, [c_char_p, P(P(srp_domain))]),
    ("srp_domain_default", srp_status, [P(P(srp_domain))]),
    ("srp_domain_destroy", None, [P(srp_domain)]),
    ("srp_domain_to_pddl", srp_status, [P(srp_domain), c_char_p, c_size_t, P(c_size_t)]),
    # robots
    ("srp_robot_load", srp_status, [c_char_p, P(P(srp_robot))]),
    ("srp_robot_destroy", None, [P(srp_robot)]),
    ("srp_robot_get_info", srp_status, [P(srp_robot), P(srp_robot_info)]),
    ("srp_robot_joint", srp_status, [P(srp_robot), c_int32, P(srp_joint_info)]),
    ("srp_robot_fk", srp_status, [P(srp_robot), P(c_double), c_int32, P(srp_pose)]),
    ("srp_robot_ik", srp_status, [P(srp_robot), P(srp_pose), P(c_double), c_int32, P(c_double)]),
    ("srp_robot_camera_pose", srp_status, [P(srp_robot), P(c_double), c_int32, P(srp_pose)]),
    # task planning
    ("srp_plan_options_init", None, [P(srp_plan_options)]),
    ("srp_plan", srp_status, [P(srp_catalog), P(srp_scene), P(srp_scene), P(srp_domain),
                              P(srp_plan_options), P(P(srp_task_plan))]),
    ("srp_task_plan_destroy", None, [P(srp_task_plan)]),
    ("srp_task_plan_action_count", srp_status, [P(srp_task_plan), P(c_int32)]),
    ("srp_task_plan_action", srp_status, [P(srp_task_plan), c_int32, P(srp_plan_action)]),
    ("srp_task_plan_action_arg", srp_status, [P(srp_task_plan), c_int32, c_int32, P(c_char_p),
                                              P(c_int32)]),
    ("srp_task_plan_stats", srp_status, [P(srp_task_plan), P(srp_plan_stats)]),
    ("srp_task_plan_problem_pddl", srp_status, [P(srp_task_plan), c_char_p, c_size_t, P(c_size_t)]),
    ("srp_task_plan_write_pddl", srp_status, [P(srp_task_plan), c_char_p]),
    ("srp_task_plan_motion", srp_status, [P(srp_task_plan), c_int32, P(srp_action_motion)]),
    ("srp_task_plan_segment", srp_status, [P(srp_task_plan), c_int32, c_int32, P(srp_motion_segment)]),
    ("srp_task_plan_segment_points", srp_status, [P(srp_task_plan), c_int32, c_int32, P(c_double),
                                                  P(c_double), P(c_double), c_int32]),
    ("srp_task_plan_replans", srp_status, [P(srp_task_plan), P(c_int32)]),
    # declared goals and PDDL problems
    ("srp_goal_create", srp_status, [P(srp_goal_relation), c_int32, P(P(srp_goal))]),
    ("srp_goal_parse", srp_status, [P(srp_catalog), c_char_p, P(P(srp_goal))]),
    ("srp_goal_destroy", None, [P(srp_goal)]),
    ("srp_goal_relation_count", srp_status, [P(srp_goal), P(c_int32)]),
    ("srp_goal_relation_at", srp_status, [P(srp_goal), c_int32, P(srp_goal_relation)]),
    ("srp_plan_goal", srp_status, [P(srp_catalog), P(srp_scene), P(srp_goal), P(srp_domain),
                                   P(srp_plan_options), P(P(srp_task_plan))]),
    ("srp_problem_load", srp_status, [P(srp_domain), c_char_p, P(P(srp_problem))]),
    ("srp_problem_parse", srp_status, [P(srp_domain), c_char_p, P(P(srp_problem))]),
    ("srp_problem_destroy", None, [P(srp_problem)]),
    ("srp_plan_pddl", srp_status, [P(srp_domain), P(srp_problem), P(srp_plan_options),
                                   P(P(srp_task_plan))]),
    # perception
    ("srp_estimate_options_init", None, [P(srp_estimate_options)]),
    ("srp_estimate", srp_status, [P(srp_catalog), P(srp_frame), P(srp_detection), c_size_t, c_int32,
                                  P(srp_estimate_options), P(P(srp_scene))]),
    ("srp_scene_estimate_info", srp_status, [P(srp_scene), P(srp_estimate_info)]),
    ("srp_scene_hypothesis_log_likelihood", srp_status, [P(srp_scene), c_int32, P(c_double)]),
    # the built-in detector
    ("srp_detector_options_init", None, [P(srp_detector_options)]),
    ("srp_detector_create_linemod", srp_status, [P(srp_catalog), P(srp_intrinsics),
                                                 P(srp_detector_options), c_char_p,
                                                 P(P(srp_detector))]),
    ("srp_detector_destroy", None, [P(srp_detector)]),
    ("srp_detector_get_info", srp_status, [P(srp_detector), P(srp_detector_info)]),
    ("srp_detect", srp_status, [P(srp_detector), P(srp_catalog), P(srp_frame),
                                P(P(srp_detections))]),
    ("srp_detections_get", srp_status, [P(srp_detections), P(P(srp_detection)), P(c_size_t)]),
    ("srp_detections_destroy", None, [P(srp_detections)]),
    ("srp_scene_settle", srp_status, [P(srp_catalog), P(srp_scene), P(c_int32), c_size_t, P(P(srp_scene))]),
    # the segment detector
    ("srp_segment_options_init", None, [P(srp_segment_options)]),
    ("srp_detector_create_segment", srp_status, [P(srp_catalog), P(srp_segment_options),
                                                 P(P(srp_detector))]),
    ("srp_detections_dropped_count", srp_status, [P(srp_detections), P(c_size_t)]),
    ("srp_detections_get_dropped", srp_status, [P(srp_detections), c_size_t, P(srp_dropped_proposal)]),
    # execution
    ("srp_controller_init", None, [P(srp_controller)]),
    ("srp_execute_options_init", None, [P(srp_execute_options)]),
    ("srp_execute", srp_status, [P(srp_catalog), P(srp_robot), P(srp_task_plan), P(srp_controller),
                                 P(srp_execute_options), P(P(srp_execution_report))]),
    ("srp_execution_report_destroy", None, [P(srp_execution_report)]),
    ("srp_execution_report_summary", srp_status, [P(srp_execution_report),
                                                  P(srp_execution_summary)]),
    ("srp_execution_report_step", srp_status, [P(srp_execution_report), c_int32,
                                               P(srp_execution_step)]),
    ("srp_execution_report_scene", srp_status, [P(srp_execution_report), P(P(srp_scene))]),
    ("srp_sim_options_init", None, [P(srp_sim_options)]),
    ("srp_sim_robot_create", srp_status, [P(srp_catalog), P(srp_robot), P(srp_scene),
                                          P(srp_sim_options), P(P(srp_sim_robot))]),
    ("srp_sim_robot_destroy", None, [P(srp_sim_robot)]),
    ("srp_sim_robot_controller", srp_status, [P(srp_sim_robot), P(srp_controller)]),
    ("srp_sim_robot_scene", srp_status, [P(srp_sim_robot), P(P(srp_scene))]),
]
del P


def bind(lib):
    """Sets restype/argtypes on every FUNCTIONS entry of a ctypes.CDLL; returns the names the
    library lacks (an older libsrp.so than this binding)."""
    missing = []
    for name, restype, argtypes in FUNCTIONS:
        try:
            fn = getattr(lib, name)
        except AttributeError:
            missing.append(name)
            continue
        fn.restype = restype
        fn.argtypes = argtypes
    return missing
