#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/utilities.h>

#include <deal.II/lac/vector.h>

#include <iostream>
#include <sstream>

namespace dcmpm
{
  template <int dim>
  std::unique_ptr<Function<dim>>
  parse_expression(const std::string &expression,
                   const std::string &constants,
                   const unsigned int n_components,
                   const bool         time_dependent,
                   const std::string &what)
  {
    std::vector<std::string> components =
      Utilities::split_string_list(expression, ';');
    DCMPM_CHECK_INPUT(components.size() >= n_components,
                      what << " = '" << expression << "' has "
                           << components.size() << " component(s) but needs "
                           << n_components << " (separate them by ';').");
    components.resize(n_components);

    std::map<std::string, double> constant_map;
    for (const std::string &pair : Utilities::split_string_list(constants, ','))
      {
        const std::vector<std::string> name_value =
          Utilities::split_string_list(pair, '=');
        DCMPM_CHECK_INPUT(name_value.size() == 2,
                          what << ": constant '" << pair
                               << "' is not of the form name=value.");
        try
          {
            constant_map[name_value[0]] =
              Utilities::string_to_double(name_value[1]);
          }
        catch (...)
          {
            throw InputError(what + ": constant '" + pair +
                             "' has no numeric value.");
          }
      }

    // pi is predefined (a user constant of that name wins).
    constant_map.emplace("pi", numbers::PI);

    auto function = std::make_unique<FunctionParser<dim>>(n_components);
    // deal.II's FunctionParser prints muparser's report to std::cerr before
    // it throws; we report the error ourselves, on one line.
    std::ostringstream muted;
    std::streambuf    *cerr_buffer = std::cerr.rdbuf(muted.rdbuf());
    try
      {
        function->initialize(FunctionParser<dim>::default_variable_names() +
                               (time_dependent ? ",t" : ""),
                             components,
                             constant_map,
                             time_dependent);
        // muparser reports unknown variables only on first evaluation.
        Vector<double> values(n_components);
        function->vector_value(Point<dim>(), values);
        std::cerr.rdbuf(cerr_buffer);
      }
    catch (const ExceptionBase &exc)
      {
        std::cerr.rdbuf(cerr_buffer);
        throw InputError(what + " = '" + expression +
                         "' cannot be parsed: " + one_line_message(exc));
      }
    return function;
  }



  template std::unique_ptr<Function<1>>
  parse_expression<1>(const std::string &,
                      const std::string &,
                      const unsigned int,
                      const bool,
                      const std::string &);
  template std::unique_ptr<Function<2>>
  parse_expression<2>(const std::string &,
                      const std::string &,
                      const unsigned int,
                      const bool,
                      const std::string &);
  template std::unique_ptr<Function<3>>
  parse_expression<3>(const std::string &,
                      const std::string &,
                      const unsigned int,
                      const bool,
                      const std::string &);
} // namespace dcmpm
