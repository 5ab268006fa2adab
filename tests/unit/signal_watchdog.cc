// SIGINT and SIGTERM always end a run (checkpoint::SignalHandlers), each
// case in a child process (fork) whose exit the test reads:
//  - a signal while the process is stuck in a loop that never looks at the
//    flag (as a step that never ends would be): the watchdog ends it with
//    exit code 128 + the signal number after the grace period (1 s here),
//    within a few seconds, and says so in one line on stderr;
//  - the same signal acknowledged by the time loop (it writes its
//    checkpoint): no watchdog, the process ends as it chooses (0 here,
//    after twice the grace period);
//  - a second signal: the process ends at once by that signal (its
//    default action), as without a handler;
//  - no signal: the flag stays 0.

#include <dcmpm/output/checkpoint_directory.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "../tests.h"
#include <sys/wait.h>
#include <unistd.h>

using namespace dcmpm;
using dealii::deallog;

namespace
{
  // Run @p child in a forked process; its wait status and the seconds it
  // took.
  template <typename Child>
  std::pair<int, double>
  in_child(const Child &child)
  {
    const auto  start = std::chrono::steady_clock::now();
    const pid_t pid   = fork();
    if (pid == 0)
      {
        child();
        _exit(0);
      }
    int status = 0;
    waitpid(pid, &status, 0);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    return {status, seconds};
  }

  // Busy for up to @p seconds without looking at any flag.
  void
  spin(const double seconds)
  {
    const auto        start = std::chrono::steady_clock::now();
    volatile unsigned count = 0;
    while (
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count() < seconds)
      ++count;
  }
} // namespace

int
main()
{
  initlog();
  for (const int signal_number : {SIGTERM, SIGINT})
    {
      const std::string name       = checkpoint::signal_name(signal_number);
      const auto [status, seconds] = in_child([signal_number]() {
        checkpoint::SignalHandlers handlers(1);
        std::raise(signal_number);
        spin(30);
        _exit(1); // the watchdog did not fire
      });
      std::cout << name << " in a stuck loop: exit "
                << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << " after "
                << seconds << " s" << std::endl;
      deallog << name << " in a loop that never ends its step: exit code "
              << 128 + signal_number << " within 10 s: "
              << yes_no(WIFEXITED(status) &&
                        WEXITSTATUS(status) == 128 + signal_number &&
                        seconds < 10)
              << std::endl;
    }

  {
    const auto [status, seconds] = in_child([]() {
      checkpoint::SignalHandlers handlers(1);
      std::raise(SIGTERM);
      if (checkpoint::SignalHandlers::received() != SIGTERM)
        _exit(2);
      checkpoint::SignalHandlers::acknowledge();
      spin(2);
      _exit(0);
    });
    std::cout << "acknowledged: exit "
              << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << " after "
              << seconds << " s" << std::endl;
    deallog << "an acknowledged signal stops the watchdog: "
            << yes_no(WIFEXITED(status) && WEXITSTATUS(status) == 0)
            << std::endl;
  }

  {
    const auto [status, seconds] = in_child([]() {
      checkpoint::SignalHandlers handlers(0);
      std::raise(SIGTERM);
      std::raise(SIGTERM);
      spin(30);
      _exit(1);
    });
    std::cout << "second signal: "
              << (WIFSIGNALED(status) ? "killed by signal " : "exit ")
              << (WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status))
              << " after " << seconds << " s" << std::endl;
    deallog << "a second SIGTERM ends the process at once by that signal: "
            << yes_no(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM &&
                      seconds < 10)
            << std::endl;
  }

  {
    checkpoint::SignalHandlers handlers(1);
    deallog << "no signal, no flag: "
            << yes_no(checkpoint::SignalHandlers::received() == 0) << std::endl;
  }
}
