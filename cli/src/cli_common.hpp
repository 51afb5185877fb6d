// Small pieces every subcommand uses: flag parsing helpers, the model flags,
// and progress output on a terminal.
#pragma once

#include <CLI/CLI.hpp>
#include <concepts>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mapfkc/format/model.hpp"
#include "mapfkc/planner/planner.hpp"
#include "mapfkc/validator/validator.hpp"

namespace mapfkc::cli {

/// "1280x720" -> {1280, 720}; InputError naming the flag otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& flag);

/// The model flags --v-max --a-max --d-max --radius --turn-time, each
/// optional; apply() overrides only what was given.
struct ModelFlags : ModelOverrides {
  void add_to(CLI::App& cmd);
};

/// The validator's options from the model flags (overrides of the plan's
/// model) and --tolerance; the rest as the validator's defaults.
validator::ValidatorOptions validator_options(const ModelFlags& model, double tolerance);

/// Checks for numeric flags, with one-line messages ("must be a positive
/// number, found '-3'"); nan and inf are refused as well.
CLI::Validator positive_number();
CLI::Validator non_negative_number();

/// A numeric option: every flag's numbers are read as the files' numbers are
/// (read_number, read_integer: decimal only, the same in any locale; formats.md,
/// "Numbers in text"), never by CLI11's own conversion, which takes
/// hexadecimal, reads a leading 0 as octal and rounds through long double.
/// `target` is a double, an integer, a std::optional of either or a
/// std::vector of either (give the option a ->delimiter(',')); a text that is
/// not such a number is refused naming the flag and the text (exit 2).
template <typename T>
CLI::Option* add_number_option(CLI::App& cmd, const std::string& names, T& target,
                               const std::string& help);

/// A whole number in [lo, hi] (e.g. --jobs, --instances), read as
/// add_number_option reads it.
CLI::Validator whole_number_in(std::int64_t lo, std::int64_t hi);

/// A whole number from 1 to the largest int (a count of agents).
CLI::Validator positive_whole_number();

/// A number in [lo, hi] (e.g. --suboptimality).
CLI::Validator number_in(double lo, double hi);

/// A --seed: a whole number in [0, 2^64); larger ones are refused, not clamped.
CLI::Validator seed_number();

/// "h1", "h2" or "h3"; InputError naming `flag` otherwise.
planner::Heuristic parse_heuristic(const std::string& name,
                                   const std::string& flag = "--heuristic");

/// --arrival-resolution for `plan` and `bench` (PlannerOptions::arrival_resolution_s).
void add_arrival_resolution_option(CLI::App& cmd, double& seconds);

/// True when stderr is a terminal (progress bars go there only).
bool stderr_is_terminal();

namespace number_flag {

// What add_number_option does with each text: an error naming `flag` and
// `text` (CLI::ValidationError, one line, exit 2) unless it is a number.
double read_flag_number(std::string_view text, const std::string& flag);
std::int64_t read_flag_integer(std::string_view text, const std::string& flag, std::int64_t lo,
                               std::int64_t hi);
std::uint64_t read_flag_unsigned(std::string_view text, const std::string& flag);

template <typename T>
void read_value(std::string_view text, T& out, const std::string& flag) {
  if constexpr (std::same_as<T, double>) {
    out = read_flag_number(text, flag);
  } else if constexpr (std::same_as<T, std::uint64_t>) {
    out = read_flag_unsigned(text, flag);
  } else {
    static_assert(std::integral<T> && sizeof(T) <= sizeof(std::int64_t));
    out =
        static_cast<T>(read_flag_integer(text, flag, std::numeric_limits<T>::min(),
                                         static_cast<std::int64_t>(std::numeric_limits<T>::max())));
  }
}

template <typename T>
void read_values(const CLI::results_t& texts, T& target, const std::string& flag) {
  read_value(texts.back(), target, flag);
}
template <typename T>
void read_values(const CLI::results_t& texts, std::optional<T>& target, const std::string& flag) {
  T value{};
  read_value(texts.back(), value, flag);
  target = value;
}
template <typename T>
void read_values(const CLI::results_t& texts, std::vector<T>& target, const std::string& flag) {
  target.clear();
  for (const std::string& text : texts) read_value(text, target.emplace_back(), flag);
}

/// The long name in "-j,--jobs" ("--jobs"), as messages name the flag.
std::string long_name(const std::string& names);

}  // namespace number_flag

template <typename T>
CLI::Option* add_number_option(CLI::App& cmd, const std::string& names, T& target,
                               const std::string& help) {
  const std::string flag = number_flag::long_name(names);
  auto read = [&target, flag](const CLI::results_t& texts) {
    if (texts.empty()) return false;
    number_flag::read_values(texts, target, flag);
    return true;
  };
  // The rest as CLI11's own add_option(name, variable) sets it up.
  CLI::Option* option = cmd.add_option(
      names, read, help, false, [&target] { return CLI::detail::checked_to_string<T, T>(target); });
  option->type_name(CLI::detail::type_name<T>());
  option->type_size(CLI::detail::type_count_min<T>::value, CLI::detail::type_count<T>::value);
  option->expected(CLI::detail::expected_count<T>::value);
  option->run_callback_for_default();
  return option;
}

}  // namespace mapfkc::cli
