// Starts the roll_advisor executable of this build as a child process for the process-level
// tests: its stdout goes to `log`, it stops by itself after `run_for_s`.
#pragma once

#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace sas::roll_advisor::test {

/// fork + exec of bin/roll_advisor --config CONFIG --domain DOMAIN --run-for-s RUN_FOR_S.
/// `append` keeps an existing log (a restarted service). Returns the child's pid (< 0: fork
/// failed).
inline pid_t start_roll_advisor(const std::filesystem::path& config, std::uint32_t domain,
                                const std::filesystem::path& log, int run_for_s,
                                bool append = false) {
  // Prepared before fork(): between fork and exec only async-signal-safe calls.
  const std::string binary = std::string(SAS_BINARY_DIR) + "/bin/roll_advisor";
  const std::string config_text = config.string();
  const std::string domain_text = std::to_string(domain);
  const std::string log_text = log.string();
  const std::string run_for_text = std::to_string(run_for_s);
  const int flags = O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log_text.c_str(), flags, 0644);
    if (fd >= 0) dup2(fd, STDOUT_FILENO);
    execl(binary.c_str(), binary.c_str(), "--config", config_text.c_str(), "--domain",
          domain_text.c_str(), "--run-for-s", run_for_text.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace sas::roll_advisor::test
