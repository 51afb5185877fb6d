// `mapfkc convert --import lacam`: a classical MAPF solution (lacam, lacam3,
// pibt2) written as a mapfkc plan, so that it can be validated and rendered.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mapfkc/format/lacam_import.hpp"
#include "mapfkc/format/plan.hpp"

namespace mapfkc::cli {
namespace {

struct ConvertFlags {
  std::string input;
  std::string import_format;
  std::string map;
  double dt = 1.0;
  std::string out;
  ModelFlags model;
};

}  // namespace

void add_convert_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ConvertFlags>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a classical MAPF solution to a mapfkc plan:\n"
      "  mapfkc convert --import lacam SOLUTION.txt --map FILE.map --dt S -o plan.json\n"
      "Each timestep lasts --dt seconds; moves run at 1/dt with speed jumps at starts and\n"
      "stops, turns fall in the wait before a move or are instant. The plan's model is the\n"
      "classical one (radius 0.5, v_max 1/dt, a_max and d_max unlimited, turn_time 0)\n"
      "unless model flags change it.");
  cmd->add_option("input", flags->input, "The solution file")->required();
  cmd->add_option("--import", flags->import_format,
                  "The solution's format: lacam (the output of lacam, lacam3 and pibt2)")
      ->required()
      ->check(CLI::IsMember({"lacam"}));
  cmd->add_option("--map", flags->map, "The .map file the solution was planned on")->required();
  cmd->add_option("--dt", flags->dt, "Seconds per timestep")->required()->check(positive_number());
  cmd->add_option("-o,--output", flags->out, "The plan to write (mapfkc.plan JSON)")->required();
  flags->model.add_to(*cmd);
  cmd->callback([flags, &exit_code] {
    Plan plan = read_lacam_solution(flags->input, map_ref_from_file(flags->map), flags->dt);
    plan.model = flags->model.apply(plan.model);
    write_plan(plan, flags->out);
    std::cout << "wrote " << flags->out << ": " << plan.agents.size() << " agents, "
              << plan.state_count() << " states\n";
    exit_code = 0;
  });
}

}  // namespace mapfkc::cli
