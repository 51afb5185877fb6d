// import_plan PATHS.txt MAP: imports an EECBS/CBSH2-RTC/PBS/LNS paths file
// through mapfkc::import and validates it; exit 0 feasible, 1 infeasible,
// 2 bad input (the contract of `mapfkc validate --import eecbs`).
#include <iostream>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/import/importer.hpp"
#include "mapfkc/validator/validator.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: import_plan PATHS.txt MAP\n";
    return 2;
  }
  try {
    mapfkc::import::ImportOptions options;
    options.map = argv[2];
    const mapfkc::Plan plan = mapfkc::import::find_importer("eecbs").read(argv[1], options);
    const mapfkc::Report report = mapfkc::validator::validate(plan);
    std::cout << (report.valid ? "feasible: " : "infeasible: ") << report.agents << " agents\n";
    return report.valid ? 0 : 1;
  } catch (const mapfkc::InputError& e) {
    std::cerr << "import_plan: " << e.what() << "\n";
    return 2;
  }
}
