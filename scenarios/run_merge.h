// `spatula merge`: the folders of a run's shards (scenarios/shard.h) made
// into one run folder, as if the run had not been sharded.
#pragma once

#include <string>
#include <vector>

#include "scenarios/log_merge.h"

namespace spatula::scenarios {

/// What to merge, and where to.
struct MergeOptions {
  std::string out_dir;                  ///< OUT: new, or an empty folder
  std::vector<std::string> shard_dirs;  ///< the shard folders, any order
  /// Merge even when trials (shifts) are missing: the reports are partial
  /// and say so. Duplicated units are refused all the same.
  bool allow_missing = false;
};

/// What a merge did.
struct MergeOutcome {
  std::string log_name;     ///< trials.jsonl or shifts.jsonl (a sweep: its cells')
  std::string report_path;  ///< OUT/report.json, OUT/service.json or OUT/sweep.json
  bool sweep = false;       ///< the shards were a sweep's
  int shard_count = 0;      ///< N of the shards' I/N
  LogMergeResult log;       ///< the units written, missing, duplicated
  std::string note;         ///< the reports' "partial: ..." note; empty when whole
};

/// Merges `options.shard_dirs` into `options.out_dir`: the shards' logs in
/// unit order (MergeLogs, streaming), OUT/scenario.json and run.json as
/// the shards' (so that OUT is the unsharded run's folder: --resume,
/// replay and compare take it), then the run's or the service's reports
/// from the merged log, and OUT/merge.json (the shards, what was missing).
/// Refused, exit 2, with nothing left in OUT: a folder that is no shard
/// (no shard.json or log), shards of another scenario, seed, fingerprint,
/// binary (shard.json's build) or shard count, a shard given twice,
/// duplicated units, or missing units (named; unless allow_missing, which
/// writes partial reports that say which). Returns 0 merged, 1 could not
/// read or write, 2 refused; `*error` says why when not 0.
/// A sweep's shards (sweep --shard I/N: folders with sweep_spec.json) go to
/// MergeSweepShards.
int MergeShards(const MergeOptions& options, MergeOutcome* outcome, std::string* error);

/// Merges the folders of a sweep's shards into `options.out_dir`: every
/// shard's sweep_spec.json the same and its shard.json of the same count
/// and binary, each shard once; each cell merged as a run folder
/// (MergeShards of the shards' cell_NN, which checks them as above), then
/// sweep_spec.json and the sweep's reports. `outcome` sums the cells' logs;
/// its report is OUT/sweep.json. Returns as MergeShards.
int MergeSweepShards(const MergeOptions& options, MergeOutcome* outcome, std::string* error);

}  // namespace spatula::scenarios
