#ifndef dcmpm_base_expressions_h
#define dcmpm_base_expressions_h

#include <deal.II/base/function.h>

#include <memory>
#include <string>

namespace dcmpm
{
  using namespace dealii;

  /**
   * A deal.II FunctionParser for a user expression with @p n_components
   * components separated by ';', in the variables x (, y (, z)) and, when
   * @p time_dependent, t. Extra trailing components are dropped, so that
   * "0; 0; -9.81" serves as a default in every dimension. @p constants is
   * "name=value, ..."; pi is predefined. A malformed expression throws an
   * InputError naming
   * @p what, the expression and muparser's reason.
   */
  template <int dim>
  std::unique_ptr<Function<dim>>
  parse_expression(const std::string &expression,
                   const std::string &constants,
                   const unsigned int n_components,
                   const bool         time_dependent,
                   const std::string &what);
} // namespace dcmpm

#endif
