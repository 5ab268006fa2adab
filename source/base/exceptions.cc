#include <dcmpm/base/exceptions.h>

#include <deal.II/base/exceptions.h>

#include <exception>
#include <fstream>
#include <limits>
#include <sstream>

#include <sys/resource.h>

namespace dcmpm
{
  std::string
  one_line_message(const dealii::ExceptionBase &exc)
  {
    std::ostringstream s;
    exc.print_info(s);
    // Fold the lines and collapse the runs of blanks that folding leaves.
    std::string out;
    for (char c : s.str())
      {
        if (c == '\n' || c == '\t')
          c = ' ';
        if (!(c == ' ' && (out.empty() || out.back() == ' ')))
          out += c;
      }
    while (!out.empty() && out.back() == ' ')
      out.pop_back();
    return out;
  }



  namespace
  {
    std::string &
    activity()
    {
      static std::string current = "starting";
      return current;
    }

    // A value of /proc/meminfo or /proc/self/status in bytes (the files
    // give kB), or -1.
    double
    proc_value(const char *file, const std::string &key)
    {
      std::ifstream in(file);
      std::string   name;
      double        value;
      std::string   unit;
      while (in >> name >> value >> unit)
        if (name == key + ":")
          return value * 1024;
      return -1;
    }
  } // namespace



  const std::string &
  current_activity()
  {
    return activity();
  }



  ActivityScope::ActivityScope(const std::string &now)
    : previous(activity())
    , exceptions(std::uncaught_exceptions())
  {
    activity() = now;
  }



  ActivityScope::~ActivityScope()
  {
    // Unwound by an exception: keep naming what failed, for the handler.
    if (std::uncaught_exceptions() == exceptions)
      activity() = previous;
  }



  double
  available_memory(const unsigned int processes_on_node)
  {
    double       available = std::numeric_limits<double>::infinity();
    const double free      = proc_value("/proc/meminfo", "MemAvailable");
    if (free >= 0)
      available = free / std::max(1u, processes_on_node);
    struct rlimit limit;
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      available =
        std::min(available,
                 double(limit.rlim_cur) -
                   std::max(0.0, proc_value("/proc/self/status", "VmSize")));
    if (getrlimit(RLIMIT_DATA, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      available =
        std::min(available,
                 double(limit.rlim_cur) -
                   std::max(0.0, proc_value("/proc/self/status", "VmData")));
    return std::max(available, 0.0);
  }
} // namespace dcmpm
