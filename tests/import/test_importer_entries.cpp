#include <doctest/doctest.h>

#include "import_checks.hpp"
#include "mapfkc/import/importer.hpp"

using namespace mapfkc;
using namespace mapfkc::import;
using namespace mapfkc::test;

TEST_CASE("importer registry: --import auto recognises each format by its content") {
  CHECK(detect_importer(import_data("libmrp/schedule.yaml")).name == "libmrp");
  CHECK(detect_importer(import_data("ccbs/log.xml")).name == "ccbs");
  CHECK(detect_importer(import_data("ccbs/kinematic.xml")).name == "ccbs");
  CHECK(detect_importer(import_data("aasipp/log.xml")).name == "aasipp");
  CHECK(detect_importer(import_data("aasipp/collide.xml")).name == "aasipp");
  CHECK(detect_importer(import_data("eecbs/paths.txt")).name == "eecbs");
}

TEST_CASE("importer registry: each entry reads its files, with --map where the format needs one") {
  ImportOptions options;
  options.map = import_data("libmrp/input.yaml");
  CHECK(find_importer("libmrp").read(import_data("libmrp/schedule.yaml"), options).agents.size() ==
        3);
  CHECK(find_importer("eecbs").read(import_data("eecbs/paths.txt"), options).agents.size() == 3);
  CHECK(find_importer("ccbs").read(import_data("ccbs/log.xml"), {}).agents.size() == 2);
  CHECK(find_importer("aasipp").read(import_data("aasipp/log.xml"), {}).agents.size() == 3);
  CHECK(
      contains(input_error([] { find_importer("eecbs").read(import_data("eecbs/paths.txt"), {}); }),
               "needs --map"));
}
