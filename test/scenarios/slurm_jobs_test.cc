// The Slurm jobs: the array and merge scripts hold what Slurm and the
// shards need, every path survives a real shell whatever it holds, and the
// options' errors name the flag.
#include "scenarios/slurm_jobs.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/subprocess.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

SlurmJobOptions Options() {
  SlurmJobOptions o;
  o.spatula_path = "/opt/spatula/bin/spatula";
  o.scenario_path = "/shared/it's a scenario.yaml";
  o.out_dir = "/shared/runs/a b";
  o.tasks = 4;
  o.cpus_per_task = 3;
  return o;
}

TEST(SlurmJobsTest, ShellQuoteSurvivesARealShell) {
  // What /bin/sh makes of the quoted word is the text itself.
  for (const std::string text : {"plain", "it's", "a b", "$(touch /tmp/x) `id` $HOME", "'", "''a'\\'", "*?;&|<>"}) {
    const ProcessResult ran = RunProcess({"/bin/sh", "-c", "printf %s " + ShellQuote(text)});
    ASSERT_TRUE(ran.ok()) << ran.output;
    EXPECT_EQ(ran.output, text);
  }
}

TEST(SlurmJobsTest, ArrayScriptRunsShardIOfNResumably) {
  const std::string s = SlurmArrayScript(Options());
  EXPECT_THAT(s, HasSubstr("#SBATCH --array=0-3\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --cpus-per-task=3\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --requeue\n"));
  EXPECT_THAT(s, Not(HasSubstr("--partition")));
  EXPECT_THAT(s, HasSubstr("SCENARIO='/shared/it'\\''s a scenario.yaml'\n"));
  EXPECT_THAT(s, HasSubstr("OUT='/shared/runs/a b'\n"));
  EXPECT_THAT(s, HasSubstr("exec \"$SPATULA\" run \"$SCENARIO\" --out \"$OUT/shard-$SLURM_ARRAY_TASK_ID\" --shard "
                           "\"$SLURM_ARRAY_TASK_ID/4\" --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --resume"));
}

TEST(SlurmJobsTest, ScriptsSetTheVariablesAShellReadsBack) {
  // The script's head, run by bash, gives back each path as it was.
  const SlurmJobOptions o = Options();
  std::string head = SlurmArrayScript(o);
  head = head.substr(0, head.find("exec "));
  const ProcessResult ran = RunProcess({"/bin/bash", "-c", head + "printf '%s|%s|%s' \"$SPATULA\" \"$SCENARIO\" \"$OUT\""});
  ASSERT_TRUE(ran.ok()) << ran.output;
  EXPECT_EQ(ran.output, o.spatula_path + "|" + o.scenario_path + "|" + o.out_dir);
}

TEST(SlurmJobsTest, MergeScriptMergesEveryShardAfterTheArray) {
  SlurmJobOptions o = Options();
  o.partition = "gpu-a";
  o.time = "1-02:00:00";
  o.account = "lab_1";
  const std::string s = SlurmMergeScript(o);
  EXPECT_THAT(s, HasSubstr("#SBATCH --partition=gpu-a\n#SBATCH --time=1-02:00:00\n#SBATCH --account=lab_1\n"));
  EXPECT_THAT(s, HasSubstr("for i in $(seq 0 3); do shards+=(\"$OUT/shard-$i\"); done"));
  EXPECT_THAT(s, HasSubstr("exec \"$SPATULA\" merge \"$OUT/merged\" \"${shards[@]}\""));
  const std::vector<std::string> argv = SbatchMergeArgv(o, "/shared/runs/a b/slurm/merge.sh", "4242");
  EXPECT_THAT(argv, ::testing::Contains("--dependency=afterok:4242"));
  EXPECT_EQ(argv.back(), "/shared/runs/a b/slurm/merge.sh");
}

TEST(SlurmJobsTest, BadOptionsNameTheFlagAndTheRange) {
  std::string error;
  SlurmJobOptions o = Options();
  o.tasks = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("--tasks = 0 must be in [1, 10000]"));
  o = Options();
  o.cpus_per_task = 300;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("--cpus-per-task = 300 must be in [1, 256]"));
  o = Options();
  o.partition = "debug\n#SBATCH --wrap=x";
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("--partition"));
  o = Options();
  o.time = "1h";
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("--time '1h' is not a Slurm time"));
  o = Options();
  o.out_dir = "runs/relative";
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("--out 'runs/relative' must be an absolute path"));
  o = Options();
  o.out_dir = "/shared/100%";
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("'%'"));
  EXPECT_TRUE(Options().IsValid(&error)) << error;
}

TEST(SlurmJobsTest, ReadsTheJobIdSbatchPrints) {
  std::string id;
  ASSERT_TRUE(ParseSbatchJobId("123\n", &id));
  EXPECT_EQ(id, "123");
  ASSERT_TRUE(ParseSbatchJobId("sbatch: warning: something\n77;cluster\n", &id));
  EXPECT_EQ(id, "77");
  EXPECT_FALSE(ParseSbatchJobId("sbatch: error: Batch job submission failed\n", &id));
}

}  // namespace
}  // namespace spatula::scenarios
