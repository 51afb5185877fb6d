// mapfkc.import_plan: other planners' plans through the importer registry
// (`--import KIND|auto`), each with the model its source assumed.
#include <filesystem>

#include "bindings.hpp"
#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"

namespace mapfkc::python {
namespace {

namespace fs = std::filesystem;

void refuse_unless(bool applies, const char* keyword, const std::string& needs) {
  if (!applies) throw InputError(keyword, "", "only for " + needs);
}

std::string import_doc() {
  std::string doc =
      "Reads another planner's plan as a mapfkc Plan (`mapfkc convert --import KIND`;\n"
      "`mapfkc validate --import KIND` then judges it). kind is one of the formats below\n"
      "or \"auto\" (recognise it; detect_format() says which).\n\n"
      "  map          The .map file the plan was made on\n"
      "  dt           Seconds per timestep (per action for LoRR) (default 1; between 1e-6\n"
      "               and 1e6)\n"
      "  lorr_paths   LoRR: \"actual\" (default, what the simulator executed) or \"planner\"\n"
      "  scen         MAPF Tracker: the MovingAI .scen with the starts and goals\n"
      "  scen_agents  MAPF Tracker: the number of agents (the first N of scen)\n\n"
      "Formats:\n";
  for (const import::Importer& importer : import::importers()) {
    doc += "  " + std::string(importer.name) + ": ";
    for (char c : importer.summary) doc += c == '\n' ? std::string("\n    ") : std::string(1, c);
    doc += "\n";
  }
  return doc +
         "Each imported plan carries the model its source assumed (docs/formats.md); the\n"
         "model keywords of validate() judge it on a real robot.";
}

}  // namespace

void bind_import(py::module_& m) {
  m.def(
      "import_plan",
      [](const std::string& kind, const fs::path& path, std::optional<fs::path> map,
         std::optional<double> dt, const std::string& lorr_paths, std::optional<fs::path> scen,
         std::optional<int> scen_agents) {
        std::vector<std::string> warnings;
        std::optional<Plan> plan;
        {
          py::gil_scoped_release release;
          const import::Importer& importer =
              kind == "auto" ? import::detect_importer(path) : import::find_importer(kind, "kind");
          // As the CLI refuses flags its format does not read.
          refuse_unless(lorr_paths == "actual" || importer.name == "lorr", "lorr_paths",
                        "kind \"lorr\"");
          refuse_unless(!scen || importer.name == "tracker", "scen", "kind \"tracker\"");
          refuse_unless(!scen_agents || importer.name == "tracker", "scen_agents",
                        "kind \"tracker\"");
          if (lorr_paths != "actual" && lorr_paths != "planner")
            throw InputError("lorr_paths", "",
                             "expected \"actual\" or \"planner\", found \"" + lorr_paths + "\"");
          if (scen_agents && *scen_agents < 1)
            throw InputError("scen_agents", "",
                             "must be a positive number, found " + std::to_string(*scen_agents));
          import::ImportOptions options;
          options.map = map;
          if (dt) {
            import::check_timestep(*dt, "dt");
            options.dt_s = dt;
          }
          options.lorr_paths =
              lorr_paths == "planner" ? import::LorrPaths::planner : import::LorrPaths::actual;
          options.scen = scen;
          options.scen_agents = scen_agents;
          options.keyword_names = true;
          options.warn = [&warnings](const std::string& w) { warnings.push_back(w); };
          plan = importer.read(path, options);
        }
        // Python's warnings (UserWarning), once the GIL is held again.
        for (const std::string& w : warnings)
          if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) != 0) throw py::error_already_set();
        return std::move(*plan);
      },
      py::arg("kind"), py::arg("path"), py::kw_only(), py::arg("map") = py::none(),
      py::arg("dt") = py::none(), py::arg("lorr_paths") = "actual", py::arg("scen") = py::none(),
      py::arg("scen_agents") = py::none(), import_doc().c_str());

  m.def(
      "detect_format",
      [](const fs::path& path) {
        py::gil_scoped_release release;
        return std::string(import::detect_importer(path).name);
      },
      py::arg("path"),
      "The format kind=\"auto\" reads `path` as (the first importer that recognises it);\n"
      "InputError naming the file when none does");

  m.def(
      "import_formats",
      [] {
        std::vector<std::string> names;
        for (const import::Importer& importer : import::importers())
          names.emplace_back(importer.name);
        return names;
      },
      "The kinds import_plan() reads, in the order \"auto\" tries them");
}

}  // namespace mapfkc::python
