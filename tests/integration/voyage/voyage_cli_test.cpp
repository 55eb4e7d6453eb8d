// The command-line peers as processes: `sas record` stops cleanly on SIGINT with every message
// in a valid file; `sas replay --as-fast-as-service` drives a service on the simulated clock
// and exits by itself at the end of the recording; `sas voyage generate` writes the recording
// of a script; a replay with nobody listening fails and says why.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "../../unit/voyage_tools/voyage_test_support.h"
#include "in_process_service.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/dds_common/participant_factory.h"
#include "sas/recording/mcap_reader.h"
#include "sas/voyage_tools/cdr_recording.h"
#include "sas/voyage_tools/input_publisher.h"
#include "sas/voyage_tools/input_samples.h"
#include "sas/voyage_tools/voyage_generator.h"

namespace {

namespace vt = sas::voyage_tools;
namespace dc = sas::dds_common;
using namespace std::chrono_literals;

const std::string kSas = std::string(SAS_BINARY_DIR) + "/bin/sas";

// Starts `sas args...` with stdout to `out` and stderr to `err`. Everything is prepared before
// fork(): between fork and exec only async-signal-safe calls.
pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(kSas.c_str()));
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int out_fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd >= 0) dup2(out_fd, STDOUT_FILENO);
    if (err_fd >= 0) dup2(err_fd, STDERR_FILENO);
    execv(kSas.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// The exit code, or -1 if it did not end within `timeout` (then it is killed).
int wait_exit(pid_t pid, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(10ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(VoyageCli, RecordStopsCleanlyOnSigint) {
  dc::DomainIdLock domain;
  const auto file = vt::test::temp_path("cli_record.mcap").string();
  const auto out = vt::test::temp_path("cli_record.out").string();
  const auto err = vt::test::temp_path("cli_record.err").string();
  const pid_t pid =
      spawn({"record", "--out", file, "--domain", std::to_string(domain.domain_id()), "--json"},
            out, err);
  ASSERT_GT(pid, 0);
  {
    dc::ParticipantPtr participant =
        dc::make_participant(domain.domain_id(), dc::Transport::kSharedMemory, "publisher");
    vt::InputPublisher publisher(*participant);
    ASSERT_TRUE(publisher.wait_for_readers(20s)) << slurp(err);
    // The recorder's readers must know our writers too (a best-effort reader drops samples of
    // unknown writers); matching on both sides takes a few ms over shared memory.
    std::this_thread::sleep_for(300ms);
    const std::uint64_t start = 1768456800ULL * 1000000000ULL;
    for (int i = 0; i < 50; ++i) {
      publisher.publish(vt::make_nav(start + std::uint64_t(i) * 1000000000ULL, 10.0, 8.0, "t"));
      std::this_thread::sleep_for(2ms);
    }
    publisher.publish(
        vt::make_spectrum(start, {4.0, 12.0, 0.0}, sas::dds::WAVE_SOURCE_RADAR, "radar", 180.0));
    publisher.publish_clock(start, 1.0);
    std::this_thread::sleep_for(300ms);
  }
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit(pid, 20s), 0) << slurp(err);
  const std::string json = slurp(out);
  EXPECT_NE(json.find("\"stopped_by\":\"SIGINT\""), std::string::npos) << json;
  // A complete file (summary, CRCs): every project topic is a channel; what was sent is there.
  const sas::recording::McapReader reader(file);
  EXPECT_TRUE(reader.has_summary());
  EXPECT_EQ(reader.channels().size(), vt::project_topics().size());
  std::map<std::string, int> counts;
  for (const auto& sample : vt::read_cdr_recording(file)) ++counts[sample.topic];
  EXPECT_EQ(counts["rt/nav/state"], 50);
  EXPECT_EQ(counts["rt/env/wave_spectrum"], 1);
  EXPECT_EQ(counts["rt/sys/clock"], 1);
  for (const auto& path : {file, out, err}) std::filesystem::remove(path);
}

TEST(VoyageCli, GenerateThenReplayAsFastAsTheServiceExitsAtTheEnd) {
  dc::DomainIdLock domain;
  const auto script = vt::test::temp_path("cli_voyage.pbtxt").string();
  const auto file = vt::test::temp_path("cli_voyage.mcap").string();
  const auto out = vt::test::temp_path("cli_replay.out").string();
  const auto err = vt::test::temp_path("cli_replay.err").string();
  vt::test::write_file(script, vt::test::kSmallVoyage);
  const pid_t generate =
      spawn({"voyage", "generate", "--script", script, "--out", file, "--json"}, out, err);
  ASSERT_EQ(wait_exit(generate, 30s), 0) << slurp(err);
  EXPECT_NE(slurp(out).find("\"messages\":614"), std::string::npos) << slurp(out);

  vt::test::InProcessService service(domain.domain_id(), 5);
  const pid_t replay = spawn({"replay", file, "--domain", std::to_string(domain.domain_id()),
                              "--as-fast-as-service", "--json"},
                             out, err);
  ASSERT_GT(replay, 0);
  ASSERT_TRUE(service.start()) << "no clock from sas replay: " << slurp(err);
  ASSERT_EQ(wait_exit(replay, 60s), 0) << slurp(err);
  const std::string json = slurp(out);
  EXPECT_NE(json.find("\"pacing\":\"as_fast_as_service\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"rt/nav/state\":601"), std::string::npos) << json;
  EXPECT_NE(json.find("\"evaluations_cancelled\":0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"simulated_s\":600"), std::string::npos) << json;
  EXPECT_GE(service.evaluations(), 12);
  for (const auto& path : {script, file, out, err}) std::filesystem::remove(path);
}

TEST(VoyageCli, ReplayWithoutAServiceSaysWhy) {
  dc::DomainIdLock domain;
  const auto file = vt::test::temp_path("cli_lonely.mcap").string();
  const auto out = vt::test::temp_path("cli_lonely.out").string();
  const auto err = vt::test::temp_path("cli_lonely.err").string();
  vt::write_cdr_recording(file,
                          vt::render_voyage(vt::parse_voyage_script(vt::test::kSmallVoyage, "s")));
  const pid_t replay = spawn({"replay", file, "--domain", std::to_string(domain.domain_id()),
                              "--as-fast-as-service", "--wait-for-readers-s", "1"},
                             out, err);
  EXPECT_EQ(wait_exit(replay, 30s), 2);
  EXPECT_NE(slurp(err).find("no service roll_advisor"), std::string::npos) << slurp(err);
  const pid_t both = spawn({"replay", file, "--rate", "2", "--realtime"}, out, err);
  EXPECT_EQ(wait_exit(both, 30s), 2);
  EXPECT_NE(slurp(err).find("give exactly one of --rate X, --realtime"), std::string::npos);
  for (const auto& path : {file, out, err}) std::filesystem::remove(path);
}

}  // namespace
