#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/output/checkpoint_directory.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include <boost/crc.hpp>
#include <fcntl.h>
#include <unistd.h>

namespace dcmpm
{
  namespace checkpoint
  {
    namespace
    {
      namespace fs = std::filesystem;

      const char *manifest_name = "manifest.txt";
      // Format 2: particle fields packed in the order of the ParticleStore
      // field list, material entries in their own subsections.
      const char *format_prefix = "dcmpm checkpoint ";
      const char *format_line   = "dcmpm checkpoint 8";

      // CRC-32 of a whole file, read in blocks.
      std::uint32_t
      file_crc(const fs::path &file)
      {
        boost::crc_32_type crc;
        std::ifstream      in(file, std::ios::binary);
        std::vector<char>  block(1 << 20);
        while (in)
          {
            in.read(block.data(), block.size());
            crc.process_bytes(block.data(), in.gcount());
          }
        return crc.checksum();
      }

      // Push a file's data to the disk before the rename that publishes it.
      bool
      flush_to_disk(const fs::path &file)
      {
        const int descriptor = ::open(file.c_str(), O_RDONLY);
        if (descriptor < 0)
          return false;
        const bool ok = (::fsync(descriptor) == 0);
        ::close(descriptor);
        return ok;
      }

      struct ManifestFile
      {
        std::string    name;
        std::uintmax_t size;
        std::uint32_t  crc;
      };

      // The manifest: its key-value lines and its file lines. Returns an
      // error message, empty if the manifest is complete.
      std::string
      parse_manifest(const fs::path                     &directory,
                     std::map<std::string, std::string> &entries,
                     std::vector<ManifestFile>          &files)
      {
        std::ifstream in(directory / manifest_name);
        if (!in)
          return "has no " + std::string(manifest_name) +
                 " (it is not a checkpoint, or its writing was cut short)";
        std::string line;
        std::getline(in, line);
        if (line != format_line && line.rfind(format_prefix, 0) == 0)
          return "is of checkpoint format " +
                 line.substr(std::strlen(format_prefix)) +
                 ", written by an earlier dcmpm; this dcmpm reads format " +
                 std::string(format_line + std::strlen(format_prefix)) +
                 " only (what each format changed: doc/architecture.md): "
                 "run the case again from its start";
        if (line != format_line)
          return "has a " + std::string(manifest_name) +
                 " that does not start with '" + format_line + "'";
        bool complete = false;
        while (std::getline(in, line))
          {
            if (line == "end")
              {
                complete = true;
                break;
              }
            const std::size_t space = line.find(' ');
            const std::string key   = line.substr(0, space);
            const std::string value =
              (space == std::string::npos ? "" : line.substr(space + 1));
            if (key == "file")
              {
                std::istringstream fields(value);
                ManifestFile       file;
                fields >> file.name >> file.size >> std::hex >> file.crc;
                if (!fields)
                  return "has a damaged line in " + std::string(manifest_name) +
                         ": '" + line + "'";
                files.push_back(file);
              }
            else
              entries[key] = value;
          }
        if (!complete)
          return "has a truncated " + std::string(manifest_name);
        return "";
      }

      // What is wrong with the checkpoint in @p directory; empty if
      // nothing.
      std::string
      damage(const fs::path &directory, const std::string &only = "")
      {
        std::map<std::string, std::string> entries;
        std::vector<ManifestFile>          files;
        const std::string message = parse_manifest(directory, entries, files);
        if (!message.empty())
          return message;
        std::set<std::string> names;
        for (const ManifestFile &file : files)
          {
            names.insert(file.name);
            if (!only.empty() && file.name != only)
              continue;
            const fs::path       path = directory / file.name;
            std::error_code      error;
            const std::uintmax_t size = fs::file_size(path, error);
            if (error)
              return "lacks its file " + file.name;
            if (size != file.size)
              return "is damaged: " + file.name + " has " +
                     std::to_string(size) + " bytes, the manifest says " +
                     std::to_string(file.size);
            if (file_crc(path) != file.crc)
              return "is damaged: the CRC-32 of " + file.name +
                     " differs from the manifest's";
          }
        for (const char *required : {"mesh", "state.bin", "parameters.prm"})
          if (names.count(required) == 0)
            return "has no " + std::string(required) + " in its manifest";
        return "";
      }

      volatile std::sig_atomic_t received_signal = 0;
      struct sigaction previous_interrupt, previous_terminate, previous_alarm;
      // The grace period in seconds (0: none), and the line the watchdog
      // prints for SIGINT and SIGTERM: composed before any signal, since a
      // handler may only write(2) what exists.
      unsigned int grace_seconds = 0;
      std::string  watchdog_message[2];

      extern "C" void
      handle_signal(const int signal_number)
      {
        if (received_signal != 0)
          {
            // The second signal: stop now, as without a handler.
            std::signal(signal_number, SIG_DFL);
            std::raise(signal_number);
            return;
          }
        received_signal = signal_number;
        // A loop that never reaches the end of its step must not make the
        // signal useless: the watchdog ends the process after the grace
        // period unless the time loop has acknowledged the signal.
        if (grace_seconds > 0)
          alarm(grace_seconds);
      }

      extern "C" void
      handle_alarm(const int)
      {
        const int          signal_number = received_signal;
        const std::string &message =
          watchdog_message[signal_number == SIGINT ? 0 : 1];
        const ssize_t written =
          write(STDERR_FILENO, message.data(), message.size());
        (void)written;
        _exit(128 + (signal_number != 0 ? signal_number : SIGTERM));
      }
    } // namespace



    std::string
    latest_directory(const std::string &output_directory)
    {
      return output_directory + "/checkpoint";
    }



    std::string
    previous_directory(const std::string &output_directory)
    {
      return output_directory + "/checkpoint-previous";
    }



    std::string
    new_directory(const std::string &output_directory)
    {
      return output_directory + "/checkpoint-new";
    }



    std::string
    locate(const std::string &argument)
    {
      fs::path path = fs::absolute(argument).lexically_normal();
      if (path.filename().empty())
        path = path.parent_path();
      DCMPM_CHECK_INPUT(fs::exists(path),
                        "--resume " << argument << ": the directory <"
                                    << path.string() << "> does not exist.");
      DCMPM_CHECK_INPUT(fs::is_directory(path),
                        "--resume " << argument << ": <" << path.string()
                                    << "> is not a directory (give the "
                                       "checkpoint directory or the run's "
                                       "output directory).");
      if (fs::exists(path / manifest_name) ||
          !fs::is_directory(path / "checkpoint"))
        return path.string();
      return (path / "checkpoint").string();
    }



    std::string
    verify(const std::string &directory, const std::string &only)
    {
      const fs::path    path(directory);
      const std::string problem = damage(path, only);
      if (problem.empty())
        return "";
      std::string    message  = "The checkpoint <" + directory + "> " + problem;
      const fs::path previous = previous_directory(path.parent_path().string());
      if (path.filename() == "checkpoint" && damage(previous).empty())
        message +=
          "; the previous one is intact: dcmpm --resume " + previous.string();
      return message + ".";
    }



    std::map<std::string, std::string>
    read_manifest(const std::string &directory)
    {
      std::map<std::string, std::string> entries;
      std::vector<ManifestFile>          files;
      const std::string message = parse_manifest(directory, entries, files);
      DCMPM_CHECK_INPUT(message.empty(),
                        "The checkpoint <" << directory << "> " << message
                                           << ".");
      return entries;
    }



    std::string
    commit(const std::string                        &output_directory,
           const std::map<std::string, std::string> &info)
    {
      const fs::path  directory = new_directory(output_directory);
      std::error_code error;
      {
        std::ofstream manifest(directory / manifest_name);
        manifest << format_line << '\n';
        for (const auto &[key, value] : info)
          manifest << key << ' ' << value << '\n';
        std::vector<fs::path> files;
        for (const auto &entry : fs::directory_iterator(directory, error))
          if (entry.path().filename() != manifest_name)
            files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path &file : files)
          {
            if (!flush_to_disk(file))
              return "Cannot write the checkpoint file <" + file.string() +
                     "> to disk.";
            manifest << "file " << file.filename().string() << ' '
                     << fs::file_size(file, error) << ' ' << std::hex
                     << file_crc(file) << std::dec << '\n';
          }
        manifest << "end\n";
        manifest.close();
        if (!manifest || error)
          return "Cannot write the checkpoint manifest in <" +
                 directory.string() + ">.";
      }
      flush_to_disk(directory / manifest_name);

      // Publish: at every moment one complete checkpoint exists.
      const fs::path latest   = latest_directory(output_directory);
      const fs::path previous = previous_directory(output_directory);
      fs::remove_all(previous, error);
      if (fs::exists(latest))
        fs::rename(latest, previous, error);
      if (!error)
        fs::rename(directory, latest, error);
      if (error)
        return "Cannot move the new checkpoint into <" + latest.string() +
               ">: " + error.message() + ".";
      return "";
    }



    SignalHandlers::SignalHandlers(const unsigned int grace_period)
    {
      received_signal = 0;
      grace_seconds   = grace_period;
      for (const int signal_number : {SIGINT, SIGTERM})
        watchdog_message[signal_number == SIGINT ? 0 : 1] =
          "dcmpm: stopped by " + signal_name(signal_number) +
          ": the step in progress did not end within " +
          std::to_string(grace_period) +
          " s ('Checkpoint/Signal grace period'); no checkpoint was "
          "written, an earlier one is intact\n";
      struct sigaction action;
      action.sa_handler = handle_signal;
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_RESTART;
      sigaction(SIGINT, &action, &previous_interrupt);
      sigaction(SIGTERM, &action, &previous_terminate);
      struct sigaction alarm_action;
      alarm_action.sa_handler = handle_alarm;
      sigemptyset(&alarm_action.sa_mask);
      alarm_action.sa_flags = 0;
      sigaction(SIGALRM, &alarm_action, &previous_alarm);
    }



    SignalHandlers::~SignalHandlers()
    {
      alarm(0);
      sigaction(SIGINT, &previous_interrupt, nullptr);
      sigaction(SIGTERM, &previous_terminate, nullptr);
      sigaction(SIGALRM, &previous_alarm, nullptr);
    }



    void
    SignalHandlers::acknowledge()
    {
      alarm(0);
    }



    int
    SignalHandlers::received()
    {
      return received_signal;
    }



    std::string
    signal_name(const int signal_number)
    {
      if (signal_number == SIGINT)
        return "SIGINT";
      if (signal_number == SIGTERM)
        return "SIGTERM";
      return "signal " + std::to_string(signal_number);
    }



    std::vector<std::string>
    subsection_lines(const std::string &prm, const std::string &name)
    {
      std::istringstream       in(prm);
      std::vector<std::string> lines;
      std::string              line;
      bool                     inside = false;
      while (std::getline(in, line))
        {
          if (!inside)
            inside = (line == "subsection " + name);
          else if (line == "end")
            break;
          else
            lines.push_back(line);
        }
      return lines;
    }
  } // namespace checkpoint



  void
  CheckpointParameters::visit(ParameterVisitor &v)
  {
    v.entry("Interval (steps)",
            interval_steps,
            dealii::Patterns::Integer(0),
            "Write a checkpoint every this many steps into "
            "OUTPUT/checkpoint (the one before is kept as "
            "OUTPUT/checkpoint-previous until the new one is complete); 0: "
            "never. Continue a run with `dcmpm --resume OUTPUT`.");
    v.entry("Interval (minutes)",
            interval_minutes,
            dealii::Patterns::Double(0),
            "Write a checkpoint whenever this many minutes of "
            "wall-clock time have passed since the start or the "
            "last checkpoint; 0: never.");
    v.entry("Write on signal",
            write_on_signal,
            "On SIGINT (Ctrl-C) or SIGTERM (a batch system's "
            "time limit), finish the current step, write a "
            "checkpoint and stop with exit code 128 + the "
            "signal number. A second signal stops at once "
            "(the previous checkpoint stays intact).");
    v.entry("Signal grace period",
            signal_grace_period,
            dealii::Patterns::Integer(0),
            "Seconds a run may take after SIGINT or SIGTERM to "
            "reach the end of its step (where it writes the checkpoint); "
            "a run that has not got there by then stops with exit code "
            "128 + the signal number and no new checkpoint, so that a "
            "signal always ends the run. 0: wait for the step however "
            "long it takes.");
    v.entry("Resume from",
            resume_from,
            dealii::Patterns::Anything(),
            "A checkpoint directory (relative to the parameter file) to "
            "continue instead of creating the bodies; the run then writes into "
            "the directory holding the checkpoint, appending to its "
            "history.csv and .pvd series. The rest of the file must describe "
            "the saved run (`dcmpm --resume DIR` uses the parameters saved in "
            "the checkpoint). Empty: a new run.");
  }
} // namespace dcmpm
