// Small pieces every subcommand uses: flag parsing helpers, the model flags,
// and progress output on a terminal.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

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

/// A --seed: a whole number in [0, 2^64); larger ones are refused, not clamped.
CLI::Validator seed_number();

/// "h1", "h2" or "h3"; InputError naming `flag` otherwise.
planner::Heuristic parse_heuristic(const std::string& name,
                                   const std::string& flag = "--heuristic");

/// --arrival-resolution for `plan` and `bench` (PlannerOptions::arrival_resolution_s).
void add_arrival_resolution_option(CLI::App& cmd, double& seconds);

/// True when stderr is a terminal (progress bars go there only).
bool stderr_is_terminal();

}  // namespace mapfkc::cli
