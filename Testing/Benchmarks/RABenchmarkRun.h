// Child processes for the benchmark programs: each side of a comparison runs in its own, so that
// its wall time and peak memory are its own.
#ifndef RABenchmarkRun_h
#define RABenchmarkRun_h

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rabench
{
struct Run
{
  double Seconds = 0, PeakMB = 0;
  int Status = -1;
};

/// Runs \a work in a child process; its wall time, peak resident memory and exit status.
inline Run InChild(const std::function<void()>& work)
{
  std::fflush(stdout); // the child must not print the parent's buffer again
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0)
  {
    work();
    _exit(0);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Run run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.PeakMB = usage.ru_maxrss / 1024.0;
  run.Status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// Runs \a argv as a child process, its output to \a log (and log.err).
inline Run RunChild(const std::vector<std::string>& argv, const std::string& log)
{
  return InChild(
    [&]()
    {
      if (!std::freopen(log.c_str(), "w", stdout) ||
        !std::freopen((log + ".err").c_str(), "w", stderr))
      {
        _exit(126);
      }
      std::vector<char*> args;
      for (const std::string& a : argv)
      {
        args.push_back(const_cast<char*>(a.c_str()));
      }
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    });
}
}

#endif
