#include "cli_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "mapfkc/base/input_error.hpp"
#include "mapfkc/base/message_text.hpp"
#include "mapfkc/format/number_text.hpp"

namespace mapfkc::cli {

std::pair<int, int> parse_size(const std::string& text, const std::string& flag) {
  const std::size_t x = text.find('x');
  const std::string_view all = text;
  const std::optional<int> w =
      x == std::string::npos ? std::nullopt : read_integer<int>(all.substr(0, x));
  const std::optional<int> h =
      x == std::string::npos ? std::nullopt : read_integer<int>(all.substr(x + 1));
  if (!w || !h || *w <= 0 || *h <= 0) {
    throw InputError(flag, "",
                     "expected WIDTHxHEIGHT with positive integers, found '" + text + "'");
  }
  return {*w, *h};
}

namespace {

CLI::Validator finite_number_check(bool zero_allowed) {
  const std::string what = zero_allowed ? "zero or a positive number" : "a positive number";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> v = read_number(text);
        if (v && (*v > 0.0 || (zero_allowed && *v == 0.0))) return {};
        return "must be " + what + ", found '" + text + "'";
      },
      zero_allowed ? "NONNEGATIVE" : "POSITIVE");
}

}  // namespace

CLI::Validator positive_number() { return finite_number_check(false); }

CLI::Validator whole_number_in(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<std::int64_t> v = read_integer<std::int64_t>(text);
        if (v && *v >= lo && *v <= hi) return {};
        return "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
               ", found " + quoted_for_message(text);
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> v = read_number(text);
        if (v && *v >= lo && *v <= hi) return {};
        return "must be a number from " + message_number(lo) + " to " + message_number(hi) +
               ", found " + quoted_for_message(text);
      },
      "FLOAT in [" + message_number(lo) + " - " + message_number(hi) + "]");
}

CLI::Validator positive_whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        IntegerError error = IntegerError::none;
        const std::optional<int> v = read_integer<int>(text, &error);
        if (v && *v > 0) return {};
        if (error == IntegerError::out_of_range)
          return "out of range: must be at most " +
                 std::to_string(std::numeric_limits<int>::max()) + ", found " +
                 quoted_for_message(text);
        return "must be a positive whole number, found " + quoted_for_message(text);
      },
      "POSITIVE");
}

namespace number_flag {

double read_flag_number(std::string_view text, const std::string& flag) {
  if (const std::optional<double> v = read_number(text)) return *v;
  throw CLI::ValidationError(flag, "must be a decimal number, found " + quoted_for_message(text));
}

std::int64_t read_flag_integer(std::string_view text, const std::string& flag, std::int64_t lo,
                               std::int64_t hi) {
  IntegerError error = IntegerError::none;
  const std::optional<std::int64_t> v = read_integer<std::int64_t>(text, &error);
  if (v && *v >= lo && *v <= hi) return *v;
  if (!v && error == IntegerError::not_an_integer)
    throw CLI::ValidationError(flag, "must be a whole number, found " + quoted_for_message(text));
  throw CLI::ValidationError(flag, "out of range: must be from " + std::to_string(lo) + " to " +
                                       std::to_string(hi) + ", found " + quoted_for_message(text));
}

std::uint64_t read_flag_unsigned(std::string_view text, const std::string& flag) {
  IntegerError error = IntegerError::none;
  if (const std::optional<std::uint64_t> v = read_integer<std::uint64_t>(text, &error)) return *v;
  if (error == IntegerError::not_an_integer)
    throw CLI::ValidationError(flag, "must be a whole number, found " + quoted_for_message(text));
  throw CLI::ValidationError(flag,
                             "out of range: must be below 2^64, found " + quoted_for_message(text));
}

std::string long_name(const std::string& names) {
  std::string best;
  std::size_t begin = 0;
  while (begin <= names.size()) {
    const std::size_t comma = std::min(names.find(',', begin), names.size());
    const std::string name = names.substr(begin, comma - begin);
    if (best.empty() || name.starts_with("--")) best = name;
    begin = comma + 1;
  }
  return best;
}

}  // namespace number_flag

CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        IntegerError error = IntegerError::none;
        if (read_integer<std::uint64_t>(text, &error)) return {};
        if (error == IntegerError::out_of_range)
          return "must be below 2^64 (18446744073709551616), found '" + text + "'";
        return "must be a whole number from 0 to 2^64-1, found '" + text + "'";
      },
      "SEED");
}
CLI::Validator non_negative_number() { return finite_number_check(true); }

void ModelFlags::add_to(CLI::App& cmd) {
  const CLI::Validator positive = positive_number();
  add_number_option(cmd, "--v-max", v_max, "Maximum speed, m/s")->check(positive)->group("Model");
  add_number_option(cmd, "--a-max", a_max, "Maximum acceleration, m/s^2")
      ->check(positive)
      ->group("Model");
  add_number_option(cmd, "--d-max", d_max, "Maximum deceleration, m/s^2 (positive)")
      ->check(positive)
      ->group("Model");
  add_number_option(cmd, "--radius", radius, "Agent radius, m")->check(positive)->group("Model");
  add_number_option(cmd, "--turn-time", turn_time, "Seconds for a 90 degree turn in place")
      ->check(non_negative_number())
      ->group("Model");
}

validator::ValidatorOptions validator_options(const ModelFlags& model, double tolerance) {
  validator::ValidatorOptions o;
  o.model = model;
  o.tolerance = tolerance;
  return o;
}

planner::Heuristic parse_heuristic(const std::string& name, const std::string& flag) {
  for (planner::Heuristic h :
       {planner::Heuristic::h1, planner::Heuristic::h2, planner::Heuristic::h3}) {
    if (name == planner::heuristic_name(h)) return h;
  }
  throw InputError(flag, "", "unknown heuristic '" + name + "' (h1, h2 or h3)");
}

void add_arrival_resolution_option(CLI::App& cmd, double& seconds) {
  add_number_option(cmd, "--arrival-resolution", seconds,
                    "Seconds: arrivals at a moving state this close to one already reached are\n"
                    "not searched again (0 = exact search; it can take exponentially long at\n"
                    "fine speed steps). Plans stay feasible; arrivals may be later by about this")
      ->check(non_negative_number())
      ->capture_default_str();
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) != 0; }

}  // namespace mapfkc::cli
