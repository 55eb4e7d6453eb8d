// The survey's cluster mode end to end on a single-node Slurm started by the test: slurmctld and
// slurmd on 127.0.0.1 with a private configuration, state and ports in a temporary directory
// (no munge: auth/none), the job array of deploy/slurm/survey.sbatch over the chunks of a
// manifest, and the merge, which must equal the local run. Skipped where Slurm is not installed
// (Debian: slurmctld slurmd slurm-client) or the test is not root (slurmd runs jobs as root).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "barge_vessel.h"
#include "campaign_fixture.h"
#include "sas/io/polar_database_file.h"
#include "sas_cli_runner.h"

namespace {

namespace fs = std::filesystem;
using sas::test::CliResult;
using sas::test::run_sas;

bool installed(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The report's rows without their date (the 11th column), sorted by identifier.
std::string rows_without_date(const fs::path& report) {
  std::ifstream in(report);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (int comma = 0; comma < 10; ++comma) start = line.find(',', start) + 1;
    rows.push_back(line.substr(0, start) + line.substr(line.find(',', start)));
  }
  std::sort(rows.begin(), rows.end());
  std::string joined;
  for (const std::string& row : rows) joined += row + "\n";
  return joined;
}

class SingleNodeSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!installed("slurmctld") || !installed("slurmd") || !installed("sbatch"))
      GTEST_SKIP() << "Slurm is not installed (slurmctld slurmd slurm-client)";
    if (::getuid() != 0) GTEST_SKIP() << "slurmd needs root";
    dir_ = fs::temp_directory_path() / ("sas_slurm_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    // Ports of this process only, so that concurrent test runs do not meet.
    const int port = 20000 + 2 * (::getpid() % 10000);
    conf_ = dir_ / "slurm.conf";
    std::ofstream(conf_) << "ClusterName=sastest\nSlurmctldHost=localhost(127.0.0.1)\n"
                            "SlurmUser=root\nSlurmdUser=root\nAuthType=auth/none\n"
                            "CredType=cred/none\nSlurmctldPort="
                         << port << "\nSlurmdPort=" << port + 1
                         << "\nStateSaveLocation=" << (dir_ / "state").string()
                         << "\nSlurmdSpoolDir=" << (dir_ / "spool").string()
                         << "\nSlurmctldPidFile=" << (dir_ / "slurmctld.pid").string()
                         << "\nSlurmdPidFile=" << (dir_ / "slurmd.pid").string()
                         << "\nSlurmctldLogFile=" << (dir_ / "slurmctld.log").string()
                         << "\nSlurmdLogFile=" << (dir_ / "slurmd.log").string()
                         << "\nProctrackType=proctrack/pgid\nTaskPlugin=task/none\n"
                            "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
                            "JobAcctGatherType=jobacct_gather/none\n"
                            "AccountingStorageType=accounting_storage/none\n"
                            "SwitchType=switch/none\nMpiDefault=none\nReturnToService=2\n"
                            "NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
                            "PartitionName=debug Nodes=localhost Default=YES "
                            "MaxTime=INFINITE State=UP\n";
    env_ = "SLURM_CONF=" + conf_.string() + " ";
    ASSERT_EQ(std::system((env_ + "slurmctld -c -i").c_str()), 0) << log();
    ASSERT_EQ(std::system((env_ + "slurmd -N localhost").c_str()), 0) << log();
    // Up when the node reports idle.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::system((env_ + "sinfo -h -o %t 2>/dev/null | grep -q idle").c_str()) != 0) {
      ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "Slurm did not come up\n" << log();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }

  void TearDown() override {
    if (dir_.empty()) return;
    // Only the two daemons this test started, by the pids they wrote.
    for (const char* name : {"slurmd.pid", "slurmctld.pid"}) {
      const pid_t pid = static_cast<pid_t>(std::atoi(text_of(dir_ / name).c_str()));
      if (pid > 1) ::kill(pid, SIGTERM);
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    fs::remove_all(dir_);
  }

  std::string log() const {
    return text_of(dir_ / "slurmctld.log") + "\n" + text_of(dir_ / "slurmd.log");
  }

  fs::path dir_, conf_;
  std::string env_;
};

TEST_F(SingleNodeSlurm, AJobArrayOverTheManifestMergesIntoTheLocalRun) {
  // The barge of the other survey tests, with a tiny database.
  const fs::path vessel = dir_ / "vessel";
  sas::test::write_barge_vessel(vessel);
  const fs::path db = dir_ / "barge.hydro";
  ASSERT_EQ(run_sas("hydro --vessel " + vessel.string() +
                    " --loading LC1 --omega 0.3:1.5:0.1 --speed-kn 0:10:5 --heading 0:180:90 "
                    "--heel 0 --out " +
                    db.string())
                .exit_code,
            0);
  const std::string survey = "survey --vessel " + vessel.string() + " --loading LC1 --db " +
                             db.string() +
                             " --lambda-over-lpp 1 --height 1.5 --heading 180:120:30 "
                             "--speed-kn 0:5:5 --duration 100 --dt 0.5 ";
  const fs::path local = dir_ / "local", cluster = dir_ / "cluster";
  const fs::path manifest = dir_ / "manifest.json";
  CliResult r = run_sas(survey + "--out " + local.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_sas(survey + "--out " + cluster.string() + " --write-manifest " + manifest.string() +
              " --chunks 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string sbatch =
      env_ + "sbatch --wait --array=0-2 --output=" + (dir_ / "task_%a.log").string() + " " +
      SAS_SOURCE_DIR + "/deploy/slurm/survey.sbatch " + manifest.string() + " " + SAS_BINARY_DIR +
      "/bin/sas >/dev/null";
  ASSERT_EQ(std::system(sbatch.c_str()), 0)
      << text_of(dir_ / "task_0.log") << text_of(dir_ / "task_1.log") << log();
  r = run_sas("survey merge --manifest " + manifest.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(rows_without_date(cluster / "report.csv"), rows_without_date(local / "report.csv"));
}

// The campaign's path (issue 22): plan, deploy/slurm/campaign.sbatch over every campaign chunk
// (two loadings x two survey chunks), merge; the database equals the one a local run merges.
TEST_F(SingleNodeSlurm, ACampaignArrayMergesIntoTheLocalCampaignDatabase) {
  const sas::test::CampaignFolder folder("slurm");
  const std::string env = folder.environment() + " ";
  const fs::path campaign = folder.write_campaign("c.pbtxt");
  const fs::path local = folder.dir() / "local", cluster = folder.dir() / "cluster";
  for (const fs::path& out : {local, cluster}) {
    const CliResult r =
        run_sas("campaign plan --campaign " + campaign.string() + " --out " + out.string(), env);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  CliResult r = run_sas("campaign run --manifest " + (local / "campaign.json").string(), env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Submitted, then polled: sbatch --wait backs off to 32 s between its checks.
  const fs::path job_id = dir_ / "campaign_job";
  const std::string sbatch =
      env_ + env + "sbatch --parsable --array=0-3 --output=" + (dir_ / "campaign_%a.log").string() +
      " " + SAS_SOURCE_DIR + "/deploy/slurm/campaign.sbatch " +
      (cluster / "campaign.json").string() + " " + SAS_BINARY_DIR + "/bin/sas >" + job_id.string();
  ASSERT_EQ(std::system(sbatch.c_str()), 0) << log();
  const std::string id = text_of(job_id).substr(0, text_of(job_id).find_first_of(";\n"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::system((env_ + "squeue -h -j " + id + " 2>/dev/null | grep -q .").c_str()) == 0) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the array did not finish\n" << log();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (std::size_t task = 0; task < 4; ++task)
    ASSERT_TRUE(fs::exists(cluster / (task < 2 ? "LC1" : "LC2") / "chunks" /
                           ("chunk_0000" + std::to_string(task % 2) + ".csv")))
        << "task " << task << ":\n"
        << text_of(dir_ / ("campaign_" + std::to_string(task) + ".log")) << log();
  for (const fs::path& out : {local, cluster}) {
    r = run_sas("campaign merge --manifest " + (out / "campaign.json").string() + " --out " +
                    (out / "db.pb").string(),
                env);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto a = sas::io::read_polar_databases((local / "db.pb").string());
  const auto b = sas::io::read_polar_databases((cluster / "db.pb").string());
  ASSERT_EQ(a.size(), 2U);
  ASSERT_EQ(b.size(), 2U);
  for (std::size_t l = 0; l < a.size(); ++l) {
    EXPECT_EQ(a[l].fingerprint.digest, b[l].fingerprint.digest);
    ASSERT_EQ(a[l].polars.size(), b[l].polars.size());
    for (std::size_t p = 0; p < a[l].polars.size(); ++p) {
      EXPECT_EQ(a[l].polars[p].max_roll_deg, b[l].polars[p].max_roll_deg);
      EXPECT_EQ(a[l].polars[p].exceedance_probability, b[l].polars[p].exceedance_probability);
      EXPECT_EQ(a[l].polars[p].p95_max_roll_deg, b[l].polars[p].p95_max_roll_deg);
    }
  }
}

}  // namespace
