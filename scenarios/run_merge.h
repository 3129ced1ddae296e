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
  std::string log_name;     ///< trials.jsonl or shifts.jsonl
  std::string report_path;  ///< OUT/report.json or OUT/service.json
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
int MergeShards(const MergeOptions& options, MergeOutcome* outcome, std::string* error);

}  // namespace spatula::scenarios
