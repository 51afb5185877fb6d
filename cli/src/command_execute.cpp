// `mapfkc execute`: drives a grid plan (ours or, imported, another
// planner's) with a robot's limits through the action dependency graph
// (execute/executor.hpp); writes the executed plan, which `mapfkc validate`
// judges with no flags. Exit 0 executed, 1 deadlock, 2 bad input.
#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "import_flags.hpp"
#include "mapfkc/base/file_io.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/execute/executor.hpp"
#include "mapfkc/format/common_fields.hpp"
#include "mapfkc/format/json_cursor.hpp"
#include "mapfkc/format/number_text.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::cli {
namespace {

struct ExecuteFlags {
  std::string input;
  std::string out;
  ImportFlags import;
  ModelFlags model;
  std::string model_file;
  std::string delay;
  std::uint64_t seed = 1;
  bool partial = false;
  bool repair = false;
  std::string passing = "switch";
  std::string stats = "text";
};

// --model robot.json: a model object, bare or as a file's "model" field.
Model read_model_file(const std::string& path) {
  const std::string text = read_text_file(path);
  const Json json = parse_json_text(text, path);
  const JsonCursor root(json, path);
  root.expect_object();
  if (auto field = root.find("model")) return read_model(*field);
  return read_model(root);
}

// The robot: --model, else the plan's own model (an imported plan has
// none worth driving), then each flag given.
Model robot_model(const ExecuteFlags& f, const Plan& plan) {
  if (!f.model_file.empty()) return f.model.apply(read_model_file(f.model_file));
  if (f.import.importing()) {
    std::string missing;
    const std::pair<bool, const char*> flags[] = {{f.model.radius.has_value(), "--radius"},
                                                  {f.model.v_max.has_value(), "--v-max"},
                                                  {f.model.a_max.has_value(), "--a-max"},
                                                  {f.model.d_max.has_value(), "--d-max"},
                                                  {f.model.turn_time.has_value(), "--turn-time"}};
    for (const auto& [given, name] : flags) {
      if (!given) missing += std::string(missing.empty() ? "" : " ") + name;
    }
    if (!missing.empty())
      throw InputError(f.input, "",
                       "an imported plan's model is the grid's (one cell per step, unlimited "
                       "acceleration): give the robot with --model FILE or " +
                           missing);
  }
  return f.model.apply(plan.model);
}

execute::Delays parse_delay(const std::string& text, std::uint64_t seed) {
  execute::Delays d;
  d.seed = seed;
  if (text.empty()) return d;
  const std::size_t comma = text.find(',');
  bool ok = comma != std::string::npos;
  if (ok) {
    const std::optional<double> p = read_number(std::string_view(text).substr(0, comma));
    const std::optional<double> s = read_number(std::string_view(text).substr(comma + 1));
    ok = p && s;
    d.probability = p.value_or(0.0);
    d.max_s = s.value_or(0.0);
  }
  // SECONDS is bounded so that the executed times stay within the plan
  // bound of 1e9 s (the library refuses the same).
  if (!ok || !(d.probability >= 0.0 && d.probability <= 1.0) || !(d.max_s >= 0.0 && d.max_s <= 1e6))
    throw InputError(
        "--delay", "",
        "expected P,SECONDS with P in [0, 1] and SECONDS in [0, 1e6], found '" + text + "'");
  return d;
}

std::string fixed(double v, int digits = 3) { return fixed_decimals(v, digits); }

std::string deadlock_line(const execute::Deadlock& d) {
  std::string line = "deadlock: agents";
  for (std::size_t i = 0; i < d.agent_ids.size(); ++i)
    line += (i ? ", " : " ") + std::to_string(d.agent_ids[i]);
  line += " at cells";
  for (std::size_t i = 0; i < d.cells.size(); ++i) {
    line += (i ? ", (" : " (") + std::to_string(static_cast<int>(d.cells[i].x)) + ", " +
            std::to_string(static_cast<int>(d.cells[i].y)) + ")";
  }
  line += ", source time " + fixed(d.source_t) + " s";
  return line;
}

struct Times {
  double wall_s = 0;
  double cpu_s = 0;
};

std::string summary_text(const execute::ExecuteResult& r, std::size_t agents, const Times& times) {
  const execute::ExecuteStats& s = r.stats;
  std::ostringstream out;
  out << "executed " << (agents - s.stuck_ids.size()) << "/" << agents << " agents: sum of costs "
      << fixed(s.sum_of_costs) << " s (source " << fixed(s.source_sum_of_costs) << " s, stretch "
      << fixed(s.stretch, 4) << "), makespan " << fixed(s.makespan) << " s (source "
      << fixed(s.source_makespan) << " s), holds " << s.holds << " (" << fixed(s.hold_s) << " s)"
      << ", passing " << (s.passing == execute::Passing::switched ? "switched" : "fixed");
  if (s.reversals) out << " (" << s.reversals << " reversals)";
  if (!s.stuck_ids.empty())
    out << ", stuck " << s.stuck_ids.size() << " (source cost "
        << fixed(s.stuck_source_sum_of_costs) << " s)";
  if (s.delays) out << ", random holds " << s.delays << " (" << fixed(s.delay_s) << " s)";
  out << ", runtime " << fixed(times.wall_s) << " s (processor " << fixed(times.cpu_s) << " s)\n";
  if (!s.held_longest.empty()) {
    out << "held longest:";
    for (const auto& [id, held] : s.held_longest) out << " " << id << " (" << fixed(held) << " s)";
    out << "\n";
  }
  return out.str();
}

std::string stats_json(const execute::ExecuteResult& r, std::size_t agents, const Times& times) {
  Json j = execute::execution_figures(r);
  j["agents"] = agents;
  j["complete"] = r.complete;
  j["runtime_s"] = times.wall_s;
  j["cpu_s"] = times.cpu_s;
  return j.dump(2) + "\n";
}

int run_execute(const ExecuteFlags& f) {
  if (f.stats == "json" && f.out.empty())
    throw InputError("--stats json", "", "needs -o FILE (the plan would share stdout)");
  if (!f.out.empty()) check_output_path(f.out);
  Plan source = f.import.load(f.input);
  execute::ExecuteOptions options;
  options.model = robot_model(f, source);
  options.delays = parse_delay(f.delay, f.seed);
  options.partial = f.partial;
  options.repair = f.repair;
  options.passing = f.passing == "fixed" ? execute::Passing::fixed : execute::Passing::switched;
  const auto began = std::chrono::steady_clock::now();
  const std::clock_t began_cpu = std::clock();
  execute::ExecuteResult result;
  try {
    result = execute::execute_plan(source, options);
  } catch (const InputError& e) {
    // The library names the plan and the model generically; name the file
    // given (the model is the plan's own unless --model gave one).
    if (e.file() == "plan") throw InputError(f.input, e.where(), e.message());
    if (e.file() == "model")
      throw InputError(f.model_file.empty() ? f.input : f.model_file, e.where(), e.message());
    throw;
  }
  // Wall and processor time of the execution alone (not reading or writing):
  // on a shared machine the second is the one to compare.
  const Times times{std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(),
                    static_cast<double>(std::clock() - began_cpu) / CLOCKS_PER_SEC};
  const std::size_t agents = source.agents.size();
  // stdout carries the plan without -o, and the JSON alone with --stats json.
  std::ostream& report = f.out.empty() || f.stats == "json" ? std::cerr : std::cout;
  for (const execute::Deadlock& d : result.deadlocks) report << deadlock_line(d) << "\n";
  for (const execute::Repaired& x : result.repaired) {
    report << "repaired: agent " << x.agent_id << " from cell (" << x.cell.x << ", " << x.cell.y
           << ") at " << fixed(x.t) << " s\n";
  }
  const bool write = result.complete || f.partial;
  if (write) {
    if (f.out.empty()) {
      std::cout << format_plan(result.plan, std::filesystem::current_path() / "plan.json");
    } else {
      write_plan(result.plan, f.out);
    }
  }
  if (f.stats == "json") {
    std::cout << stats_json(result, agents, times);
  } else {
    report << summary_text(result, agents, times);
  }
  if (!result.complete) {
    std::string detail;
    if (f.repair) {
      for (std::size_t i = 0; i < result.stats.stuck_ids.size(); ++i)
        detail += (i ? ", " : "") + std::to_string(result.stats.stuck_ids[i]);
      detail += ": --repair found no way home";
    }
    if (!result.stats.parked_ids.empty()) {
      std::string ids;
      for (std::size_t i = 0; i < result.stats.parked_ids.size(); ++i)
        ids += (i ? ", " : "") + std::to_string(result.stats.parked_ids[i]);
      detail += std::string(detail.empty() ? "" : "; ") + "the source has no path for " + ids +
                " (planner.without_path): parked at the start";
    }
    if (!result.stats.stuck_at_goal_ids.empty()) {
      detail += std::string(detail.empty() ? "" : "; ") +
                std::to_string(result.stats.stuck_at_goal_ids.size()) +
                " of them stand on their own goal cell on the way through, which validate "
                "counts as arrived";
    }
    const std::string stuck = detail.empty() ? "" : " (" + detail + ")";
    std::cerr << "mapfkc: " << result.stats.stuck_ids.size() << " of " << agents
              << " agents never reach their goal" << stuck << "; "
              << (f.partial  ? "wrote the executed part, the stuck agents held where they stop\n"
                  : f.repair ? "nothing written (--partial writes the executed part)\n"
                             : "nothing written (--repair brings them home, --partial writes the "
                               "executed part)\n");
  }
  return result.complete ? 0 : 1;
}

}  // namespace

void add_execute_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ExecuteFlags>();
  CLI::App* cmd = app.add_subcommand(
      "execute",
      "Drive a grid plan with a robot's limits: each agent follows its cells (waits\n"
      "dropped) as fast as v_max, a_max, d_max and turn_time allow, and enters a cell only\n"
      "after the agent that came before it in the source plan has left it (an action\n"
      "dependency graph), so the result is collision-free under any delay and\n"
      "`mapfkc validate OUT.json` accepts it with no flags.\n"
      "Exit 0 executed, 1 deadlock (a cycle in the order: listed), 2 bad input.\n"
      "  mapfkc execute PLAN.json -o OUT.json [--radius R --v-max V ...]\n"
      "  mapfkc execute --import KIND|auto FILE --map M.map --model robot.json -o OUT.json");
  cmd->add_option("input", flags->input,
                  "The plan (mapfkc.plan JSON); with --import, the foreign solution file")
      ->required();
  cmd->add_option("-o,--output", flags->out,
                  "Where to write the executed mapfkc.plan (atomically); without it the plan\n"
                  "goes to stdout and the summary to stderr");
  flags->import.add_to(*cmd);
  flags->model.add_to(*cmd);
  cmd->add_option("--model", flags->model_file,
                  "The robot as a JSON file: a model object (radius, v_max, a_max, d_max,\n"
                  "turn_time) or any mapfkc file with a \"model\"; model flags override it")
      ->check(CLI::ExistingFile);
  cmd->add_option("--delay", flags->delay,
                  "P,SECONDS: at each cell but the goal an agent stops and holds for a uniform\n"
                  "random time below SECONDS with probability P (the order still holds, so the\n"
                  "plan stays collision-free)");
  add_number_option(*cmd, "--seed", flags->seed, "Seed of --delay (the same seed, the same holds)")
      ->check(seed_number())
      ->capture_default_str();
  cmd->add_flag("--partial", flags->partial,
                "On a deadlock, still write the executed part: the agents that cannot go on\n"
                "stay where they stop (validate then reports their goals)");
  cmd->add_flag("--repair", flags->repair,
                "On a deadlock, bring the agents left standing home one at a time once the\n"
                "others have parked, each around the disks at rest (stepping one aside to\n"
                "break a rotation); lists each repaired agent with the cell and time where its\n"
                "new path begins; exit 1 naming those it cannot bring home");
  cmd->add_option("--passing", flags->passing,
                  "switch: where the later of two agents bound for a cell stands waiting there\n"
                  "before the earlier has set off towards it, it goes first, wherever the order\n"
                  "stays free of cycles (without --delay the fixed order is kept when that saves\n"
                  "nothing); fixed: always the source plan's order")
      ->check(CLI::IsMember({"switch", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--stats", flags->stats,
                  "text: a summary line; json: the costs before and after, holds, deadlocks,\n"
                  "events on stdout (needs -o)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->footer(
      "The robot: for a mapfkc plan, the plan's model unless --model or model flags give\n"
      "it (a fixed-speed plan's null a_max/d_max need --a-max/--d-max); for an imported plan\n"
      "--model or all of --radius --v-max --a-max --d-max --turn-time. The written plan's\n"
      "model is that robot. Costs are the times each agent reaches its goal for good.\n"
      "See docs/execute.md.\n" +
      import_formats_help());
  cmd->callback([flags, &exit_code] { exit_code = run_execute(*flags); });
}

}  // namespace mapfkc::cli
