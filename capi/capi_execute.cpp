// srp_execute through the C ABI: the host's controller callbacks adapted to execute::Controller,
// the execution report, and the simulated robot as a controller.
#include "capi/capi_motion.hpp"
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"

#include <cmath>
#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {
namespace {

// execute::Controller over srp_controller callbacks. Exceptions never cross into the host: the
// callbacks are C functions; what they return is all we read.
class CallbackController : public execute::Controller {
 public:
  CallbackController(const srp_controller& c, int dof) : c_(c), dof_(dof) {}

  bool execute_trajectory(const motion::Trajectory& t, std::string& why) override {
    const auto n = int32_t(t.size());
    times_.assign(t.times.begin(), t.times.end());
    positions_.resize(size_t(n) * size_t(dof_));
    velocities_.resize(size_t(n) * size_t(dof_));
    for (int32_t i = 0; i < n; ++i)
      for (int j = 0; j < dof_; ++j) {
        positions_[size_t(i * dof_ + j)] = t.positions[size_t(i)][j];
        velocities_[size_t(i * dof_ + j)] = t.velocities[size_t(i)][j];
      }
    const int32_t r = c_.execute_trajectory(c_.user, n, dof_, times_.data(), positions_.data(), velocities_.data());
    if (r != 0) why = "controller execute_trajectory returned " + std::to_string(r);
    return r == 0;
  }
  bool set_gripper(double opening, bool close, std::string& why) override {
    const int32_t r = c_.set_gripper(c_.user, opening, close ? 1 : 0);
    if (r != 0) why = std::string("controller set_gripper(") + (close ? "close" : "open") + ") returned " + std::to_string(r);
    return r == 0;
  }
  std::optional<Eigen::VectorXd> joint_state() override {
    if (!c_.joint_state) return std::nullopt;
    Eigen::VectorXd q(dof_);
    if (c_.joint_state(c_.user, q.data(), dof_) != 0 || !q.allFinite()) return std::nullopt;
    return q;
  }
  std::optional<execute::Observation> observe() override {
    if (!c_.observe) return std::nullopt;
    srp_frame f;
    srp_frame_init(&f);
    if (c_.observe(c_.user, &f) != 0) return std::nullopt;
    FrameInput in = frame_from_c(&f, "controller observe() frame");
    execute::Observation o;
    o.depth = std::move(in.depth);
    o.camera = in.camera;
    o.camera_from_table = in.camera_from_table;
    return o;
  }
  bool report(const execute::StepReport& s) override {
    if (!c_.report) return true;
    std::string observed;
    for (const auto& r : s.observed_relations) observed += (observed.empty() ? "" : "; ") + r;
    srp_execution_step step{};
    step.struct_size = sizeof step;
    step.index = s.index;
    step.action = s.action.c_str();
    step.success = s.success ? 1 : 0;
    step.message = s.message.c_str();
    step.observed = observed.c_str();
    step.seconds = s.seconds;
    return c_.report(c_.user, &step) == 0;
  }

 private:
  srp_controller c_;
  int dof_;
  std::vector<double> times_, positions_, velocities_;
};

srp_controller controller_from_c(const srp_controller* in) {
  require_not_null(in, "controller");
  srp_controller defaults;
  srp_controller_init(&defaults);
  const srp_controller c = read_versioned(in, defaults, "controller");
  if (!c.execute_trajectory) fail(SRP_E_INVALID_ARG, "controller->execute_trajectory is NULL (required)");
  if (!c.set_gripper) fail(SRP_E_INVALID_ARG, "controller->set_gripper is NULL (required)");
  return c;
}

execute::ExecuteOptions execute_options_from_c(const srp_execute_options* in, const motion::ManipulationOptions& motion) {
  srp_execute_options defaults;
  srp_execute_options_init(&defaults);
  const srp_execute_options o = read_versioned(in, defaults, "options");
  execute::ExecuteOptions e;
  if (o.max_replans < 0) fail(SRP_E_INVALID_ARG, "options->max_replans is " + std::to_string(o.max_replans) + " (expected >= 0)");
  if (o.perceive != 0 && o.perceive != 1) fail(SRP_E_INVALID_ARG, "options->perceive is " + std::to_string(o.perceive) + " (expected 0 or 1)");
  if (o.particles < 1 || o.particles > 100000) fail(SRP_E_INVALID_ARG, "options->particles is " + std::to_string(o.particles) + " (expected 1..100000)");
  if (o.iterations < 1 || o.iterations > 100000) fail(SRP_E_INVALID_ARG, "options->iterations is " + std::to_string(o.iterations) + " (expected 1..100000)");
  if (o.threads < 0) fail(SRP_E_INVALID_ARG, "options->threads is " + std::to_string(o.threads) + " (expected >= 0)");
  require_finite(o.confirm_distance, "options->confirm_distance");
  if (o.confirm_distance < 0) fail(SRP_E_INVALID_ARG, "options->confirm_distance must be >= 0");
  e.max_replans = o.max_replans;
  e.perceive = o.perceive != 0;
  e.estimate.particles = o.particles;
  e.estimate.iterations = o.iterations;
  e.estimate.threads = o.threads;
  e.confirm_distance = o.confirm_distance;
  e.motion = motion;
  return e;
}

// The simulator's callbacks (user = srp_sim_robot*).
int32_t sim_execute(void* user, int32_t n, int32_t dof, const double* times, const double* positions, const double* velocities) {
  auto* sim = static_cast<srp_sim_robot*>(user);
  motion::Trajectory t;
  for (int32_t i = 0; i < n; ++i) {
    t.times.push_back(times[i]);
    t.positions.emplace_back(Eigen::Map<const Eigen::VectorXd>(positions + size_t(i) * size_t(dof), dof));
    t.velocities.emplace_back(Eigen::Map<const Eigen::VectorXd>(velocities + size_t(i) * size_t(dof), dof));
  }
  std::string why;
  try {
    return sim->sim->execute_trajectory(t, why) ? 0 : 1;
  } catch (...) {
    return 2;
  }
}

int32_t sim_gripper(void* user, double opening, int32_t close) {
  std::string why;
  try {
    return static_cast<srp_sim_robot*>(user)->sim->set_gripper(opening, close != 0, why) ? 0 : 1;
  } catch (...) {
    return 2;
  }
}

int32_t sim_joint_state(void* user, double* q, int32_t dof) {
  const auto s = static_cast<srp_sim_robot*>(user)->sim->joint_state();
  if (!s || s->size() != dof) return 1;
  for (int32_t i = 0; i < dof; ++i) q[i] = (*s)[i];
  return 0;
}

int32_t sim_observe(void* user, srp_frame* out) {
  auto* sim = static_cast<srp_sim_robot*>(user);
  try {
    const auto o = sim->sim->observe();
    if (!o) return 1;
    sim->depth = o->depth.pixels;
    srp_frame_init(out);
    out->intrinsics = {o->camera.fx, o->camera.fy, o->camera.cx, o->camera.cy, o->camera.width, o->camera.height};
    out->depth.data = sim->depth.data();
    out->depth.width = o->camera.width;
    out->depth.height = o->camera.height;
    out->depth.stride_bytes = int32_t(sizeof(float)) * o->camera.width;
    out->depth.format = SRP_DEPTH_F32;
    out->depth.depth_scale = 1.0;
    if (o->camera_from_table) {
      out->has_camera_from_table = 1;
      out->camera_from_table = pose_to_c(*o->camera_from_table);
    }
    return 0;
  } catch (...) {
    return 2;
  }
}

const srp_execution_report& report_ref(const srp_execution_report* r) {
  require_not_null(r, "report");
  return *r;
}

}  // namespace
}  // namespace srp::capi

extern "C" {

SRP_API void srp_controller_init(srp_controller* controller) {
  if (!controller) return;
  *controller = srp_controller{};
  controller->struct_size = sizeof(srp_controller);
}

SRP_API void srp_execute_options_init(srp_execute_options* options) {
  if (!options) return;
  const srp::execute::ExecuteOptions d;
  *options = srp_execute_options{};
  options->struct_size = sizeof(srp_execute_options);
  options->max_replans = d.max_replans;
  options->perceive = d.perceive ? 1 : 0;
  options->particles = d.estimate.particles;
  options->iterations = d.estimate.iterations;
  options->threads = d.estimate.threads;
  options->confirm_distance = d.confirm_distance;
}

SRP_API srp_status srp_execute(const srp_catalog* catalog, const srp_robot* robot, const srp_task_plan* plan,
                               const srp_controller* controller, const srp_execute_options* options, srp_execution_report** out) {
  if (out) *out = nullptr;
  return guarded("srp_execute", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(robot, "robot");
    require_not_null(plan, "plan");
    if (!plan->motion || !plan->inputs) srp::fail(SRP_E_INVALID_ARG, "plan: made without a robot (srp_plan_options.robot), it has no motion to execute");
    const srp_controller c = srp::capi::controller_from_c(controller);
    const auto& in = *plan->inputs;
    const srp::execute::ExecuteOptions eo = srp::capi::execute_options_from_c(options, in.motion);
    const srp::motion::TaskPlanner task_planner = [&](const srp::Scene& from, const srp::motion::PlanConstraints& constraints) {
      return srp::capi::task_plan(catalog->catalog, from, in.goal, in.domain, in.options, in.goal_near_pairs, constraints);
    };
    srp::capi::CallbackController adapter(c, robot->model.dof());
    auto handle = std::make_unique<srp_execution_report>();
    handle->report = srp::execute::execute_plan(robot->model, catalog->catalog, in.initial, in.goal, task_planner, *plan->motion,
                                                adapter, eo);
    for (const auto& s : handle->report.steps) {
      std::string joined;
      for (const auto& r : s.observed_relations) joined += (joined.empty() ? "" : "; ") + r;
      handle->observed.push_back(joined);
    }
    *out = handle.release();
  });
}

SRP_API void srp_execution_report_destroy(srp_execution_report* report) { delete report; }

SRP_API srp_status srp_execution_report_summary(const srp_execution_report* report, srp_execution_summary* out) {
  return guarded("srp_execution_report_summary", [&] {
    const srp::execute::ExecutionReport& r = srp::capi::report_ref(report).report;
    srp_execution_summary s{};
    s.struct_size = sizeof s;
    s.success = r.success ? 1 : 0;
    s.cancelled = r.cancelled ? 1 : 0;
    s.replans = r.replans;
    s.num_steps = int32_t(r.steps.size());
    s.final_observed = r.final_observed ? 1 : 0;
    s.seconds = r.seconds;
    s.message = r.message.c_str();
    srp::capi::write_versioned(out, s, "out");
  });
}

SRP_API srp_status srp_execution_report_step(const srp_execution_report* report, int32_t index, srp_execution_step* out) {
  return guarded("srp_execution_report_step", [&] {
    const srp_execution_report& h = srp::capi::report_ref(report);
    const auto n = int32_t(h.report.steps.size());
    if (index < 0 || index >= n) srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    const srp::execute::StepReport& st = h.report.steps[size_t(index)];
    srp_execution_step s{};
    s.struct_size = sizeof s;
    s.index = st.index;
    s.action = st.action.c_str();
    s.success = st.success ? 1 : 0;
    s.message = st.message.c_str();
    s.observed = h.observed[size_t(index)].c_str();
    s.seconds = st.seconds;
    srp::capi::write_versioned(out, s, "out");
  });
}

SRP_API srp_status srp_execution_report_scene(const srp_execution_report* report, srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_execution_report_scene", [&] {
    const srp_execution_report& h = srp::capi::report_ref(report);
    require_not_null(out, "out");
    auto scene = std::make_unique<srp_scene>();
    scene->scene = h.report.final_scene;
    *out = scene.release();
  });
}

SRP_API void srp_sim_options_init(srp_sim_options* options) {
  if (!options) return;
  const srp::execute::SimOptions d;
  *options = srp_sim_options{};
  options->struct_size = sizeof(srp_sim_options);
  options->seed = d.seed;
  options->sensor_noise = d.sensor_noise ? 1 : 0;
  options->fail_trajectory = d.fail_trajectory;
  options->table_size_x = d.table_size_x;
  options->table_size_y = d.table_size_y;
}

SRP_API srp_status srp_sim_robot_create(const srp_catalog* catalog, const srp_robot* robot, const srp_scene* truth,
                                        const srp_sim_options* options, srp_sim_robot** out) {
  if (out) *out = nullptr;
  return guarded("srp_sim_robot_create", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(robot, "robot");
    require_not_null(truth, "truth");
    srp_sim_options defaults;
    srp_sim_options_init(&defaults);
    const srp_sim_options o = srp::capi::read_versioned(options, defaults, "options");
    if (o.sensor_noise != 0 && o.sensor_noise != 1) srp::fail(SRP_E_INVALID_ARG, "options->sensor_noise must be 0 or 1");
    if (o.fail_trajectory < -1) srp::fail(SRP_E_INVALID_ARG, "options->fail_trajectory must be >= -1");
    srp::capi::require_finite(o.table_size_x, "options->table_size_x");
    srp::capi::require_finite(o.table_size_y, "options->table_size_y");
    if (o.table_size_x <= 0 || o.table_size_y <= 0) srp::fail(SRP_E_INVALID_ARG, "options->table_size_x/y must be > 0");
    srp::execute::SimOptions so;
    so.seed = o.seed;
    so.sensor_noise = o.sensor_noise != 0;
    so.fail_trajectory = o.fail_trajectory;
    so.table_size_x = o.table_size_x;
    so.table_size_y = o.table_size_y;
    if (!truth->scene.camera_from_table) srp::fail(SRP_E_INVALID_ARG, "truth: the scene needs a table frame (camera_from_table)");
    auto handle = std::make_unique<srp_sim_robot>();
    handle->sim = std::make_unique<srp::execute::SimulatedRobot>(robot->model, catalog->catalog, truth->scene, so);
    *out = handle.release();
  });
}

SRP_API void srp_sim_robot_destroy(srp_sim_robot* sim) { delete sim; }

SRP_API srp_status srp_sim_robot_controller(srp_sim_robot* sim, srp_controller* out) {
  return guarded("srp_sim_robot_controller", [&] {
    require_not_null(sim, "sim");
    require_not_null(out, "out");
    srp_controller c;
    srp_controller_init(&c);
    c.user = sim;
    c.execute_trajectory = srp::capi::sim_execute;
    c.set_gripper = srp::capi::sim_gripper;
    c.joint_state = srp::capi::sim_joint_state;
    c.observe = srp::capi::sim_observe;
    srp::capi::write_versioned(out, c, "out");
  });
}

SRP_API srp_status srp_sim_robot_scene(const srp_sim_robot* sim, srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_sim_robot_scene", [&] {
    require_not_null(sim, "sim");
    require_not_null(out, "out");
    auto scene = std::make_unique<srp_scene>();
    scene->scene = sim->sim->scene();
    *out = scene.release();
  });
}

}  // extern "C"
