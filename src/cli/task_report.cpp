#include "cli/task_report.hpp"

#include "io/image_io.hpp"

#include <cstdio>
#include <filesystem>

namespace srp::cli {

namespace {

RgbImage strip(const std::vector<const execute::Observation*>& views) {
  const int w = views.front()->camera.width, h = views.front()->camera.height, gap = 8;
  RgbImage out(int(views.size()) * w + (int(views.size()) - 1) * gap, h, {255, 255, 255});
  for (size_t k = 0; k < views.size(); ++k) {
    const RgbImage o = make_overlay(views[k]->depth, *views[k]->labels, nullptr);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) out.at(int(k) * (w + gap) + x, y) = o.at(x, y);
  }
  return out;
}

}  // namespace

nlohmann::json report_task(const execute::TrayTaskResult& r, const std::string& directory, const std::string& stem) {
  write_rgb_png(strip({&r.goal_view, &r.start_view, &r.final_view}), (std::filesystem::path(directory) / (stem + ".png")).string());
  const execute::TaskVerdict& v = r.verdict;
  nlohmann::json executed = nlohmann::json::array();
  for (const auto& s : r.executed)
    executed.push_back({{"action", s.action}, {"success", s.success}, {"message", s.message}, {"observed", s.observed_relations}});
  std::printf("%-40s %s  true %s  steps %2d  replans %d  perception %.1f s  planning %.2f s  execution %.1f s%s%s\n", r.name.c_str(),
              r.success ? "ok  " : "FAIL", r.true_success ? "ok  " : "FAIL", r.steps, r.replans, r.perception_s, r.planning_s,
              r.execution_s, r.message.empty() ? "" : "  ", r.message.c_str());
  for (const auto& p : v.problems) std::printf("    true scene: %s\n", p.c_str());
  std::fflush(stdout);
  return {{"task", r.name},
          {"success", r.success},
          {"true_success", r.true_success},
          {"verdict",
           {{"relations_hold", v.relations_hold},
            {"rest_as_goal", v.rest_as_goal},
            {"supported", v.supported},
            {"penetration_free", v.penetration_free},
            {"stable", v.stable},
            {"problems", v.problems}}},
          {"goal_relations", r.goal_relations},
          {"start_relations", r.start_relations},
          {"final_relations", r.final_relations},
          {"missing", r.missing},
          {"steps", r.steps},
          {"executed", executed},
          {"planning_notes", r.planning_notes},
          {"replans", r.replans},
          {"message", r.message},
          {"perception_s", r.perception_s},
          {"planning_s", r.planning_s},
          {"execution_s", r.execution_s},
          {"strip", stem + ".png"}};
}

}  // namespace srp::cli
