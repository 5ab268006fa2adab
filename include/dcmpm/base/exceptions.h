#ifndef dcmpm_base_exceptions_h
#define dcmpm_base_exceptions_h

#include <sstream>
#include <stdexcept>
#include <string>

namespace dealii
{
  class ExceptionBase;
}

/**
 * dcmpm: an explicit material point method with the distribution coefficient
 * algorithm for small-mass nodes, built on deal.II.
 */
namespace dcmpm
{
  /**
   * Exit codes of the dcmpm executable. They are distinct so that scripts
   * (the stable-step bisection, the test harness) can tell a bad input from
   * a numerical instability without parsing messages.
   */
  namespace ExitCode
  {
    /// The run finished.
    constexpr int success = 0;
    /// The input (command line, parameter file, mesh file, bodies) is wrong.
    constexpr int input_error = 2;
    /// The stability monitor stopped the run.
    constexpr int instability = 3;
    /// Anything else: a bug or an unexpected library error.
    constexpr int internal_error = 4;
    /// A particle left the mesh under 'Particles leaving the mesh = error'.
    constexpr int particle_left_mesh = 5;
    /// A consistent-mass CG solve did not converge.
    constexpr int solver_failure = 6;
    /// Stopped by signal N (SIGINT, SIGTERM) after writing a checkpoint:
    /// 128 + N, the shell's convention for a process ended by a signal.
    constexpr int interrupted_base = 128;
  } // namespace ExitCode

  /**
   * A mistake in what the user gave us. The message is one line that names
   * the cause; the executable prints it and exits with ExitCode::input_error.
   * We use a plain std::runtime_error instead of a deal.II exception because
   * deal.II's messages are multi-line reports aimed at developers.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * Raised by the stability monitor. The message is the one-line diagnosis
   * (step, time, dt, the node where the blow-up started, its mass ratio and a
   * hint); the executable exits with ExitCode::instability.
   */
  class InstabilityError : public std::runtime_error
  {
  public:
    explicit InstabilityError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * The message of a deal.II exception (its print_info(), without the
   * developer-oriented file and line) folded onto one line.
   */
  std::string
  one_line_message(const dealii::ExceptionBase &exc);

  /**
   * A particle moved outside the mesh while the parameters say this is an
   * error. The executable exits with ExitCode::particle_left_mesh.
   */
  class ParticleLeftMeshError : public std::runtime_error
  {
  public:
    explicit ParticleLeftMeshError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * The run stopped on SIGINT or SIGTERM after writing a checkpoint. The
   * message says where the checkpoint is and how to continue; the
   * executable exits with ExitCode::interrupted_base + signal().
   */
  class InterruptedError : public std::runtime_error
  {
  public:
    InterruptedError(const std::string &message, const int signal_number)
      : std::runtime_error(message)
      , signal_number(signal_number)
    {}

    /// The signal that stopped the run.
    int
    signal() const
    {
      return signal_number;
    }

  private:
    int signal_number;
  };

/**
 * Throw an InputError with the streamed message when @p cond is false.
 * Used for user errors in Release builds too, like deal.II's AssertThrow.
 */
#define DCMPM_CHECK_INPUT(cond, message)                        \
  do                                                            \
    {                                                           \
      if (!(cond))                                              \
        {                                                       \
          std::ostringstream dcmpm_check_stream_;               \
          dcmpm_check_stream_ << message;                       \
          throw ::dcmpm::InputError(dcmpm_check_stream_.str()); \
        }                                                       \
  } while (false)

  /**
   * What the program is building or doing now ("building the mesh",
   * "creating the particles of Body 0", ...), for the message of an
   * std::bad_alloc: "out of memory while ...". Set with ActivityScope.
   */
  const std::string &
  current_activity();

  /// Sets current_activity() for its lifetime and restores it after
  /// (not when an exception unwinds it: the handler reports the activity).
  class ActivityScope
  {
  public:
    explicit ActivityScope(const std::string &activity);
    ~ActivityScope();
    ActivityScope(const ActivityScope &) = delete;
    ActivityScope &
    operator=(const ActivityScope &) = delete;

  private:
    std::string previous;
    int         exceptions;
  };

  /**
   * The memory this process may still allocate, in bytes: the smaller of
   * the free memory of the machine (MemAvailable in /proc/meminfo) shared
   * by the processes of this run on the machine (@p processes_on_node),
   * and what the address-space and data-segment limits (ulimit -v, -d)
   * leave beyond what the process uses now. Infinity where neither is
   * known.
   */
  double
  available_memory(const unsigned int processes_on_node = 1);

} // namespace dcmpm

#endif
