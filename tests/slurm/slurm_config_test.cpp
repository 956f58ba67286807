// The batch command of a ComponentStaticsEvaluator (what a Slurm job runs and how its outputs are
// read), the [executor] kind = "slurm" keys of a campaign file, their errors (file:line, table,
// key), and `pantopt run` refusing the built-in model on Slurm before anything is submitted. No
// cluster needed (not labelled `slurm`).
#include <gtest/gtest.h>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"
#include "pantopt/pantograph/component_statics_evaluator.hpp"
#include "pantopt/pantograph/model_evaluator.hpp"
#include "support/campaign_workspace.hpp"

namespace pantopt::test_support {
namespace {

// The truth campaign with `executor` as its [executor] table's body.
std::string with_executor(const std::string& executor) {
  std::string text = CampaignText().text();
  const std::string local = "kind = \"local\"\nmax_parallel = 1\n";
  text.replace(text.find(local), local.size(), executor);
  return text;
}

doe::CampaignSpec parsed(const std::string& text) {
  return doe::parse_campaign_spec(text, "study.toml", process_temp_dir().path().string());
}

std::string error_of(const std::string& text) {
  try {
    parsed(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// The line of the [executor] table's first key in with_executor()'s text.
int executor_line() {
  const std::string text = with_executor("@");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find('@'), '\n'));
}

TEST(SlurmCampaignFile, ReadsEveryKey) {
  const doe::CampaignSpec spec = parsed(with_executor(
      "kind = \"slurm\"\nmax_parallel = 4\npartition = \"cfd\"\ntime_limit = 30\n"
      "cpus_per_job = 8\nmemory = \"2G\"\nsbatch_options = [\"--account=aero\", \"--qos=long\"]\n"
      "poll_interval_s = 0.5\njob_name_prefix = \"baffle\"\n"));
  EXPECT_EQ(spec.executor.kind, doe::ExecutorKind::slurm);
  EXPECT_EQ(spec.executor.max_parallel, 4);
  const SlurmSettings& s = spec.executor.slurm;
  EXPECT_EQ(s.max_parallel, 4);
  EXPECT_EQ(s.partition, "cfd");
  EXPECT_EQ(s.time_limit, "30");
  EXPECT_EQ(s.cpus_per_job, 8);
  EXPECT_EQ(s.memory, "2G");
  EXPECT_EQ(s.sbatch_options, (std::vector<std::string>{"--account=aero", "--qos=long"}));
  EXPECT_EQ(s.poll_interval_s, 0.5);
  EXPECT_EQ(s.job_name_prefix, "baffle");
  // The refinement batch follows max_parallel, as with a local executor: one wave of jobs
  // (max_parallel / 2 angles, each in both directions).
  EXPECT_EQ(spec.refine.batch, 2);

  const doe::CampaignSpec defaults = parsed(with_executor("kind = \"slurm\"\n"));
  EXPECT_EQ(defaults.executor.slurm.time_limit, "");
  EXPECT_EQ(defaults.executor.slurm.poll_interval_s, 2.0);
  EXPECT_EQ(defaults.executor.slurm.cpus_per_job, 1);
  EXPECT_EQ(parsed(with_executor("kind = \"slurm\"\ntime_limit = \"1-00:30:00\"\n"))
                .executor.slurm.time_limit,
            "1-00:30:00");
}

TEST(SlurmCampaignFile, ErrorsNameTheLineTableAndKey) {
  const std::string at = "study.toml:" + std::to_string(executor_line() + 1) + ": [executor] ";
  EXPECT_EQ(error_of(with_executor("kind = \"slurm\"\ntime_limit = \"half an hour\"\n")),
            at + "time_limit 'half an hour' is not a Slurm time: write minutes (\"30\"), "
                 "\"HH:MM:SS\" or \"D-HH:MM:SS\"");
  EXPECT_EQ(error_of(with_executor("kind = \"slurm\"\ntime_limit = 0\n")),
            at + "time_limit must be at least 1 minute, got 0");
  EXPECT_EQ(error_of(with_executor("kind = \"slurm\"\nmemory = \"lots\"\n")),
            at + "memory 'lots' is not a Slurm size: write a number with K, M, G or T (\"2G\")");
  EXPECT_EQ(error_of(with_executor("kind = \"slurm\"\npoll_interval_s = 0\n")),
            at + "poll_interval_s must be a number of seconds in (0, 1e+07], got 0");
  EXPECT_EQ(error_of(with_executor("kind = \"slurm\"\npoll_interval_s = 1e300\n")),
            at + "poll_interval_s must be a number of seconds in (0, 1e+07], got 1e+300");
  EXPECT_NE(error_of(with_executor("kind = \"slurm\"\nsbatch_options = [\"-A\", 3]\n"))
                .find(at + "sbatch_options must be an array of strings"),
            std::string::npos);
  EXPECT_EQ(error_of(with_executor("kind = \"local\"\npartition = \"cfd\"\n")),
            at + "partition applies to kind = \"slurm\" only");
  EXPECT_NE(error_of(with_executor("kind = \"slurm\"\npartiton = \"cfd\"\n"))
                .find(at + "unknown key 'partiton' (did you mean 'partition'?)"),
            std::string::npos);
}

TEST(SlurmCampaignFile, RunRefusesTheBuiltInModelOnSlurm) {
  CliWorkspace work;
  work.write("model.toml",
             "[campaign]\nname = \"m\"\n\n[problem]\nangle_deg = [-17, 17]\nspeed_kmh = 350\n"
             "static_uplift_N = 80\nwindow_N = [110, 180]\n\n[evaluator]\nkind = \"model\"\n\n"
             "[executor]\nkind = \"slurm\"\n");
  const CliResult r = work.run({"run", "model.toml"});
  EXPECT_NE(r.exit_status, 0);
  EXPECT_NE(r.err.find("[executor] kind = \"slurm\" runs a command per point as a batch job"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("use [evaluator] kind = \"command\""), std::string::npos) << r.err;
}

// A Slurm job's outputs read through the decorator give what evaluate() gives: loads -> uplift.
TEST(ComponentStaticsBatchCommand, FinishAppliesTheStaticsLikeEvaluate) {
  TempDir dir;
  const std::string json = R"({"components": {"panhead": {"Fz_N": 10}, "baffles": {"Fz_N": 2.5}}})";
  CommandSettings s;
  s.argv = {"/bin/cat", dir.write("result.json", json + "\n")};
  const pantograph::ComponentStaticsEvaluator evaluator(std::make_unique<CommandEvaluator>(s), "");
  const BatchCommand* batch = evaluator.batch_command();
  ASSERT_NE(batch, nullptr);
  const DesignPoint point{4.75, Direction::upstream, 350.0};
  const EvaluationContext context{dir.file("runs/p1"), "p1"};
  const PreparedCommand command = batch->prepare(point, context);
  EXPECT_EQ(command.argv, s.argv);
  std::ofstream(command.stdout_path) << "solver log\n" << json << "\n";
  const Evaluation from_job = batch->finish(point, context, FinishedRun{});
  ASSERT_TRUE(from_job.ok()) << from_job.message;
  EXPECT_NEAR(*from_job.uplift_N, 12.5, 1e-9);
  const Evaluation local = evaluator.evaluate(point, {dir.file("runs/p2"), "p2"});
  ASSERT_TRUE(local.ok()) << local.message;
  EXPECT_EQ(*local.uplift_N, *from_job.uplift_N);

  // Unusable loads fail the job's evaluation the same way.
  std::ofstream(command.stdout_path) << R"({"components": {"roof": {"Fz_N": 1}}})"
                                     << "\n";
  const Evaluation bad = batch->finish(point, context, FinishedRun{});
  EXPECT_EQ(bad.status, EvaluationStatus::failed);
  EXPECT_NE(bad.message.find("roof"), std::string::npos) << bad.message;
}

TEST(ComponentStaticsBatchCommand, AnInProcessEvaluatorHasNone) {
  const auto model = pantograph::make_model_evaluator("");
  EXPECT_EQ(model->batch_command(), nullptr);
  const pantograph::ComponentStaticsEvaluator wrapped(pantograph::make_model_evaluator(""), "");
  EXPECT_EQ(wrapped.batch_command(), nullptr);
}

}  // namespace
}  // namespace pantopt::test_support
