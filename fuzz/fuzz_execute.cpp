// libFuzzer, a property: a random grid plan (a small map, a few agents
// walking cell to cell one step per second, read as lacam would write it)
// driven by the executor is either refused by name (InputError: the source
// collides, agents share cells, …), or a deadlock it reports, or a plan the
// validator finds no fault in under the robot's model.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/execute/executor.hpp"
#include "mapfkc/import/lacam_import.hpp"
#include "mapfkc/validator/validator.hpp"

namespace {

/// The input's bytes one at a time; zeros once they run out.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  unsigned next() { return at_ < size_ ? data_[at_++] : 0U; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  const int width = 2 + static_cast<int>(bytes.next() % 6);
  const int height = 2 + static_cast<int>(bytes.next() % 6);
  std::vector<std::string> rows(static_cast<std::size_t>(height), std::string(width, '.'));
  for (std::string& row : rows)
    for (char& c : row)
      if (bytes.next() % 5 == 0) c = '@';
  const int agents = 1 + static_cast<int>(bytes.next() % 4);
  const int steps = 1 + static_cast<int>(bytes.next() % 12);
  // Each agent walks from a free cell, each step staying or moving to a free
  // neighbour (a blocked or outside one is a wait).
  std::vector<std::vector<mapfkc::Cell>> paths;
  for (int a = 0; a < agents; ++a) {
    mapfkc::Cell at{static_cast<int>(bytes.next() % width),
                    static_cast<int>(bytes.next() % height)};
    if (rows[at.y][at.x] != '.') return 0;
    std::vector<mapfkc::Cell> path{at};
    for (int t = 0; t < steps; ++t) {
      static constexpr int kDx[] = {0, 1, 0, -1, 0};
      static constexpr int kDy[] = {0, 0, 1, 0, -1};
      const unsigned d = bytes.next() % 5;
      const mapfkc::Cell next{at.x + kDx[d], at.y + kDy[d]};
      if (next.x >= 0 && next.y >= 0 && next.x < width && next.y < height &&
          rows[next.y][next.x] == '.')
        at = next;
      path.push_back(at);
    }
    paths.push_back(std::move(path));
  }
  std::string text = "agents=" + std::to_string(agents) + "\nsolution=\n";
  for (int t = 0; t <= steps; ++t) {
    text += std::to_string(t) + ":";
    for (const auto& path : paths)
      text += "(" + std::to_string(path[t].x) + "," + std::to_string(path[t].y) + "),";
    text += "\n";
  }
  mapfkc::MapRef map;
  map.grid = mapfkc::Grid(rows);
  mapfkc::execute::ExecuteOptions options;
  options.model = mapfkc::Model{0.35 + 0.1 * (bytes.next() % 2), 1.0 + (bytes.next() % 3), 1.0, 1.0,
                                0.5 * (bytes.next() % 3)};
  mapfkc::execute::ExecuteResult result;
  try {
    const mapfkc::Plan source = mapfkc::import::parse_lacam_solution(text, "fuzz.txt", map, 1.0);
    result = mapfkc::execute::execute_plan(source, options);
  } catch (const mapfkc::InputError&) {
    return 0;  // a named refusal
  }
  if (!result.complete) {
    if (result.deadlocks.empty()) __builtin_trap();  // incomplete without saying why
    return 0;
  }
  const mapfkc::Report report = mapfkc::validator::validate(result.plan, {});
  if (!report.valid) __builtin_trap();
  return 0;
}
