#include <dcmpm/exceptions.h>

#include <deal.II/base/exceptions.h>

#include <sstream>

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
} // namespace dcmpm
