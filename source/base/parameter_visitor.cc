#include <dcmpm/base/parameter_visitor.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <sstream>

namespace dcmpm
{
  using namespace dealii;

  namespace
  {
    // The default text of a number: the shortest that reads back the same.
    std::string
    to_text(const double value)
    {
      for (int digits = 6; digits <= 17; ++digits)
        {
          std::ostringstream out;
          out.precision(digits);
          out << value;
          if (std::stod(out.str()) == value)
            return out.str();
        }
      return std::to_string(value);
    }

    template <typename T>
    std::string
    list_text(const std::vector<T> &values)
    {
      std::string text;
      for (const T &v : values)
        {
          if (!text.empty())
            text += ", ";
          if constexpr (std::is_floating_point_v<T>)
            text += to_text(v);
          else
            text += std::to_string(v);
        }
      return text;
    }
  } // namespace



  template <typename T, typename>
  void
  ParameterVisitor::entry(const std::string           &name,
                          T                           &value,
                          const Patterns::PatternBase &pattern,
                          const std::string           &documentation)
  {
    if (declaring())
      {
        std::string text;
        if constexpr (std::is_floating_point_v<T>)
          text = to_text(value);
        else
          text = std::to_string(value);
        prm.declare_entry(name, text, pattern, documentation);
      }
    else if constexpr (std::is_floating_point_v<T>)
      value = prm.get_double(name);
    else
      value = prm.get_integer(name);
  }



  template <typename T>
  void
  ParameterVisitor::entry(const std::string           &name,
                          std::vector<T>              &values,
                          const Patterns::PatternBase &pattern,
                          const std::string           &documentation)
  {
    if (declaring())
      {
        prm.declare_entry(name, list_text(values), pattern, documentation);
        return;
      }
    values.clear();
    for (const std::string &s :
         Utilities::split_string_list(prm.get(name), ','))
      {
        if constexpr (std::is_floating_point_v<T>)
          values.push_back(Utilities::string_to_double(s));
        else
          values.push_back(Utilities::string_to_int(s));
      }
  }



  void
  ParameterVisitor::entry(const std::string &name,
                          bool              &value,
                          const std::string &documentation)
  {
    if (declaring())
      prm.declare_entry(name,
                        value ? "true" : "false",
                        Patterns::Bool(),
                        documentation);
    else
      value = prm.get_bool(name);
  }



  void
  ParameterVisitor::entry(const std::string           &name,
                          std::string                 &value,
                          const Patterns::PatternBase &pattern,
                          const std::string           &documentation)
  {
    if (declaring())
      prm.declare_entry(name, value, pattern, documentation);
    else
      value = prm.get(name);
  }



  std::string
  ParameterVisitor::selection_text(const std::string              &name,
                                   const std::string              &current,
                                   const std::vector<std::string> &names,
                                   const std::string &documentation)
  {
    if (!declaring())
      return prm.get(name);
    std::string list;
    for (const std::string &n : names)
      list += (list.empty() ? "" : "|") + n;
    prm.declare_entry(name, current, Patterns::Selection(list), documentation);
    return current;
  }



  template void
  ParameterVisitor::entry(const std::string &,
                          double &,
                          const Patterns::PatternBase &,
                          const std::string &);
  template void
  ParameterVisitor::entry(const std::string &,
                          unsigned int &,
                          const Patterns::PatternBase &,
                          const std::string &);
  template void
  ParameterVisitor::entry(const std::string &,
                          int &,
                          const Patterns::PatternBase &,
                          const std::string &);
  template void
  ParameterVisitor::entry(const std::string &,
                          std::vector<double> &,
                          const Patterns::PatternBase &,
                          const std::string &);
  template void
  ParameterVisitor::entry(const std::string &,
                          std::vector<unsigned int> &,
                          const Patterns::PatternBase &,
                          const std::string &);
} // namespace dcmpm
