#include "study/process_pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace girdle::study {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  pid_t pid;
  std::size_t job;
  Clock::time_point start;
  bool timed_out = false;
};

pid_t start(const ProcessJob& job) {
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);  // the parent died before prctl
    const int fd = open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(argv[0], argv.data());
    const char msg[] = "cannot execute the solver\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  return pid;
}

}  // namespace

void runProcesses(const std::vector<ProcessJob>& jobs, int workers,
                  const std::function<void(const ProcessJob&, const ProcessEnd&)>& on_end) {
  if (workers < 1) throw std::invalid_argument("--workers must be at least 1");
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < workers) {
      running.push_back({start(jobs[next]), next, Clock::now()});
      ++next;
    }
    bool any_ended = false;
    for (std::size_t r = 0; r < running.size();) {
      Running& p = running[r];
      int status = 0;
      const pid_t got = waitpid(p.pid, &status, WNOHANG);
      if (got == 0) {
        const double age = std::chrono::duration<double>(Clock::now() - p.start).count();
        const double limit = jobs[p.job].timeout_s;
        if (limit > 0.0 && age > limit && !p.timed_out) {
          kill(p.pid, SIGKILL);
          p.timed_out = true;
        }
        ++r;
        continue;
      }
      ProcessEnd end;
      end.seconds = std::chrono::duration<double>(Clock::now() - p.start).count();
      end.timed_out = p.timed_out;
      end.exit_code = got < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      const std::size_t job = p.job;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(r));
      on_end(jobs[job], end);
      any_ended = true;
    }
    if (!any_ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace girdle::study
