#include "bench_plot.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "mapfkc/render/line_plot.hpp"

namespace mapfkc::cli {
namespace {

struct Mean {
  double sum = 0;
  int count = 0;
  void add(double v) {
    sum += v;
    ++count;
  }
  double value() const { return count == 0 ? 0.0 : sum / count; }
};

// Mean runtime over all runs and mean cost over solved runs, per series key.
struct SeriesMeans {
  std::map<double, Mean> runtime;  // by speed step
  std::map<double, Mean> cost;
};

std::string number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

std::vector<std::string> maps_in_order(const std::vector<bench::BenchRow>& rows) {
  std::vector<std::string> maps;
  for (const bench::BenchRow& r : rows) {
    if (std::find(maps.begin(), maps.end(), r.map) == maps.end()) maps.push_back(r.map);
  }
  return maps;
}

}  // namespace

void write_bench_plot(const std::vector<bench::BenchRow>& rows, const bench::BenchConfig& config,
                      const std::filesystem::path& out_png) {
  const Model& model = config.model;
  std::vector<render::PlotPanel> panels;
  for (const std::string& map : maps_in_order(rows)) {
    std::map<std::string, SeriesMeans> kinematic;  // by heuristic
    // The one-speed methods by (executed, speed), key 0: the fixed-speed
    // baselines first, then the same plans run by the executor.
    std::map<std::pair<bool, double>, SeriesMeans> fixed;
    int agents = 0;
    for (const bench::BenchRow& r : rows) {
      if (r.map != map) continue;
      agents = r.agents;
      const bool one_speed = r.mode != "kinematic";
      SeriesMeans& s =
          one_speed ? fixed[{r.mode == "execute", r.fixed_speed}] : kinematic[r.heuristic];
      const double key = one_speed ? 0.0 : r.speed_step;
      s.runtime[key].add(r.runtime_s);
      if (r.solved) s.cost[key].add(r.sum_of_costs);
    }
    const std::string setting = map + ", " + std::to_string(agents) + " agents, v_max " +
                                number(model.v_max) + ", a " + number(model.a_max.value_or(0)) +
                                ": ";
    render::PlotPanel runtime{setting + "average runtime", "speed step (m/s)", "runtime (s)", {}};
    render::PlotPanel cost{
        setting + "average sum of costs", "speed step (m/s)", "sum of costs (s)", {}};
    for (const auto& [heuristic, means] : kinematic) {
      render::PlotSeries rt{"SIPP-MAPFKC " + heuristic, {}, std::nullopt};
      render::PlotSeries c{"SIPP-MAPFKC " + heuristic, {}, std::nullopt};
      for (const auto& [step, mean] : means.runtime) rt.points.emplace_back(step, mean.value());
      for (const auto& [step, mean] : means.cost) c.points.emplace_back(step, mean.value());
      runtime.series.push_back(std::move(rt));
      cost.series.push_back(std::move(c));
    }
    for (const auto& [method, means] : fixed) {
      const auto& [executed, speed] = method;
      const std::string label = (executed ? "execute " : "fixed speed ") + number(speed) + " m/s";
      runtime.series.push_back({label, {}, means.runtime.at(0.0).value()});
      if (means.cost.count(0.0)) cost.series.push_back({label, {}, means.cost.at(0.0).value()});
    }
    panels.push_back(std::move(runtime));
    panels.push_back(std::move(cost));
  }
  render::render_line_plots(panels, render::LinePlotOptions{}, out_png);
}

}  // namespace mapfkc::cli
