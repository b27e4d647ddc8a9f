// Runs commands as child processes, at most N at a time, each with its own log file and a
// wall-clock timeout. Processes, not threads: a solve calls Ipopt with Debian's sequential
// MUMPS, which is not thread-safe, and a crashing solve must not take the study down.
//
// A child dies with its parent (Linux PR_SET_PDEATHSIG): killing `girdle study run` leaves no
// solve running behind it, so a rerun never races a leftover writer.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace girdle::study {

struct ProcessJob {
  std::string id;
  std::vector<std::string> argv;  ///< argv[0] is the executable's path
  std::string log_path;           ///< stdout and stderr
  double timeout_s = 0.0;         ///< 0: none
};

struct ProcessEnd {
  int exit_code = 0;       ///< the exit status, or −signal if the process was killed
  bool timed_out = false;  ///< killed (SIGKILL) when its timeout passed
  double seconds = 0.0;    ///< wall time
};

/// Runs all jobs in order, `workers` at a time; on_end is called (in this process) as each ends.
/// Throws std::runtime_error if a process cannot be started.
void runProcesses(const std::vector<ProcessJob>& jobs, int workers,
                  const std::function<void(const ProcessJob&, const ProcessEnd&)>& on_end);

}  // namespace girdle::study
