#include "apps/slurm_scripts.h"

#include <gtest/gtest.h>

namespace tooluse::apps {
namespace {

TEST(ArraySpec, CompressesRuns) {
  EXPECT_EQ(array_spec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_spec({0, 2, 3, 4, 5, 9}), "0,2-5,9");
  EXPECT_EQ(array_spec({7}), "7");
  EXPECT_EQ(array_spec({1, 3}), "1,3");
}

SlurmJobs demo() {
  SlurmJobs j;
  j.settings.conditions = {"H1", "H0-MB"};
  j.settings.trials = 3;
  j.settings.iterations = 500;
  j.settings.seed_base = 10;
  j.settings.out = "runs/x";
  j.tasks = {1, 4, 5};
  j.planned = 6;
  j.tooluse = "/opt/t/bin/tooluse";
  j.workdir = "/data/me";
  j.folder = "/data/me/runs/x/slurm";
  j.time = "0-00:07:00";
  j.mem = "256M";
  j.notes = {"a note"};
  return j;
}

TEST(TrialsScript, HoldsTheArrayTheResourcesAndTheTaskCommand) {
  const std::string s = trials_script(demo());
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --array=1,4-5\n", "#SBATCH --time=0-00:07:00\n", "#SBATCH --mem=256M\n",
        "#SBATCH --cpus-per-task=1\n", "#SBATCH --chdir=/data/me\n",
        "#SBATCH --output=/data/me/runs/x/slurm/logs/trial-%A_%a.log\n",
        "#SBATCH --job-name=tooluse-x\n", "# a note\n",
        "# Tasks to run: 3 of 6 (the other 3 are finished).\n",
        "# task I runs trial I mod 3 (seed 10 + trial) of condition I div 3 in the order H1 "
        "H0-MB.\n"}) {
    EXPECT_NE(s.find(line), std::string::npos) << line << " not in\n" << s;
  }
  EXPECT_EQ(s.find("--partition"), std::string::npos) << "no partition given";
  EXPECT_NE(s.find("\nexec /opt/t/bin/tooluse sweep --conditions H1,H0-MB --trials 3 --iterations "
                   "500 --out runs/x --seed-base 10 "),
            std::string::npos)
      << s;
  EXPECT_NE(s.find(" --task \"$SLURM_ARRAY_TASK_ID\"\n"), std::string::npos) << s;
}

TEST(ReportScript, RunsTheReportOnTheSweepFolder) {
  SlurmJobs j = demo();
  j.partition = "short";
  const std::string s = report_script(j);
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --job-name=tooluse-x-report\n"), std::string::npos) << s;
  EXPECT_EQ(s.find("--array"), std::string::npos) << s;
  EXPECT_NE(s.find("\nexec /opt/t/bin/tooluse report runs/x\n"), std::string::npos) << s;
}

}  // namespace
}  // namespace tooluse::apps
