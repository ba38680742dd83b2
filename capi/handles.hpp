// The opaque handles behind the C ABI's forward-declared structs.
#pragma once

#include "model/catalog.hpp"
#include "render/renderer.hpp"

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

struct srp_catalog {
  srp::Catalog catalog;  // immutable after load
  // The OSMesa reference renderer for srp_render, made on first use. It caches this catalog's meshes
  // on the GPU side, so it lives and dies with the catalog. Guarded by osmesa_mutex.
  std::mutex osmesa_mutex;
  std::unique_ptr<srp::DepthRenderer> osmesa;
};

#include "core/scene.hpp"

struct srp_scene {
  srp::Scene scene;
  // Filled by srp_estimate only.
  struct EstimateInfo {
    std::vector<double> hypothesis_log_likelihoods;
    int best_hypothesis = -1, num_candidates = 0, filters_run = 0;
    bool timed_out = false;
    double seconds = 0;
  };
  std::optional<EstimateInfo> estimate;
};

#include "scene/rearrange.hpp"
#include "task/strips.hpp"

#include <srp/srp.h>

#include <string>
#include <vector>

struct srp_scene_graph {
  srp::scene::SceneGraph graph;  // immutable after build
};

struct srp_domain {
  srp::task::Domain domain;  // immutable after load
  std::string pddl;          // the text srp_domain_to_pddl returns
};

// One plan action as the C ABI reports it; strings are owned here (srp_plan_action points into them).
struct srp_task_plan_step {
  std::string text;
  srp_plan_action action{};  // name / text / establishes point into `plan.steps` and `text`
};

#include "motion/robot_model.hpp"
#include "motion/task_and_motion.hpp"

struct srp_robot {
  srp::motion::RobotModel model;  // immutable after load
};

struct srp_task_plan {
  srp::scene::RearrangePlan plan;  // immutable after srp_plan; with a robot: steps = the moved ones
  std::optional<srp::motion::TaskMotionPlan> motion;  // set when planned with a robot
  // What srp_execute needs to replan (kept when planned with a robot).
  struct Inputs {
    srp::Scene initial, goal;
    srp::task::Domain domain;
    srp::scene::RearrangeOptions options;
    std::vector<std::pair<int, int>> goal_near_pairs;
    srp::motion::ManipulationOptions motion;
    const srp_robot* robot = nullptr;
  };
  std::optional<Inputs> inputs;
  std::string domain_pddl;         // the domain it was planned in, as PDDL (for write_pddl)
  std::vector<srp_task_plan_step> steps;
};

#include "execute/closed_loop.hpp"
#include "execute/sim_robot.hpp"

struct srp_execution_report {
  srp::execute::ExecutionReport report;
  std::vector<std::string> observed;  // per step: the observed relations joined with "; "
};

struct srp_sim_robot {
  std::unique_ptr<srp::execute::SimulatedRobot> sim;
  std::vector<float> depth;  // the last observation, which srp_controller.observe points into
};

#include "perceive/linemod_detector.hpp"
#include "perceive/segment_detector.hpp"

struct srp_detector {
  // Exactly one of the two; immutable after create.
  std::optional<srp::LinemodDetector> linemod;
  std::optional<srp::SegmentDetector> segment;
  bool from_cache = false;
  double build_seconds = 0;
};

struct srp_detections {
  std::vector<srp_detection> array;  // class_ids / class_scores point into the two below
  std::vector<int32_t> class_ids;
  std::vector<double> class_scores;
  std::vector<srp::Proposal> dropped;  // a segment detector's dropped regions, with reasons
};

// ---- Declared goals and PDDL problems (capi_goal.cpp) ----
struct srp_goal {
  std::vector<srp::scene::GoalRelation> relations;  // immutable after creation
};

struct srp_problem {
  srp::task::Problem problem;  // immutable after load; checked against domain_name's domain
  std::string domain_name;
};
