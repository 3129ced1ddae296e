#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/quantities.h"
#include "planner/world.h"
#include "scenarios/shard.h"

namespace spatula::cli {

/// A CLI11 check that an option's value lies in `quantity`'s range
/// (common/quantities.h), failing with the same message as the libraries'
/// checks: "--blade-friction: blade_friction = 5 is out of range [0.05, 2]".
/// `allow_infinity`: +inf (no bound, e.g. no height cap) passes too.
CLI::Validator InRange(const Quantity& quantity, bool allow_infinity = false);

/// A CLI11 check that a value is a finite number ("'nan' is not a finite number").
CLI::Validator FiniteNumber();

/// Adds option `name` that CLI11 parses into `*point`: N comma-separated
/// numbers (X,Y or X,Y,Z), each finite; a bad one is named by its axis
/// ("--burger: y = nan is not a finite number"). Ranges that depend on the
/// world (the grill) are checked where the world is loaded.
template <std::size_t N>
CLI::Option* AddPointOption(CLI::App* command, const std::string& name, std::array<double, N>* point,
                            const std::string& help);

/// Adds option `name` that CLI11 parses into `*values`: between `min_count`
/// and `max_count` comma-separated finite numbers.
CLI::Option* AddNumberListOption(CLI::App* command, const std::string& name, std::vector<double>* values,
                                 int min_count, int max_count, const std::string& help);

/// Adds `--transcription paper|condensed|auto` (planner::Transcription, its
/// current value the default) into `*transcription`.
CLI::Option* AddTranscriptionOption(CLI::App* command, planner::Transcription* transcription,
                                    const std::string& help);

/// Adds `--cost natural|paper` (the planner's CostModel, default natural),
/// `--velocity-weight W` and `--time-weight W` (the natural cost's
/// joint-speed and duration terms), all into `*options`.
void AddCostOptions(CLI::App* command, planner::PlannerOptions* options);

/// Adds `--planner KIND` (a registered planner kind, trials/planner_factory.h;
/// default collocation) into `*kind`. The kind is checked when the command
/// runs (CheckPlannerKind), since a program may register its own first.
CLI::Option* AddPlannerKindOption(CLI::App* command, std::string* kind);

/// False with "--planner KIND is not registered (registered: ...)" when `kind`
/// is not a registered planner kind; commands then exit 2.
bool CheckPlannerKind(const std::string& kind, std::string* error);

/// Adds `--flip-max-height M` (PlannerOptions::flip_max_height_m; inf: no
/// cap) into `*options`.
void AddFlipMaxHeightOption(CLI::App* command, planner::PlannerOptions* options);

/// Adds `--shard I/N` (scenarios/shard.h ParseShard: 0 <= I < N) into
/// `*shard`; a bad value fails the parse (exit 2) with ParseShard's message.
CLI::Option* AddShardOption(CLI::App* command, scenarios::Shard* shard, const std::string& units);

}  // namespace spatula::cli
