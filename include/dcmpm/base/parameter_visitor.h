#ifndef dcmpm_base_parameter_visitor_h
#define dcmpm_base_parameter_visitor_h

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dealii
{
  class ParameterHandler;
  namespace Patterns
  {
    class PatternBase;
  }
} // namespace dealii

namespace dcmpm
{
  /**
   * One pass over the entries of a subsection, so that each entry is named
   * once: a parameter struct's visit() lists its entries with the member
   * they fill, and the visitor either declares them (default: the member's
   * current value, i.e. its initializer) or reads them back. The caller has
   * entered the subsection.
   *
   *   void SimulationParameters::visit(ParameterVisitor &v)
   *   {
   *     v.entry("End time", end_time, Patterns::Double(0), "...");
   *     v.selection("Time step mode", time_step_mode,
   *                 {{"fixed", TimeStepMode::fixed}, {"cfl", ...}}, "...");
   *   }
   */
  class ParameterVisitor
  {
  public:
    enum class Mode
    {
      /// ParameterHandler::declare_entry() with the member as default.
      declare,
      /// Set the member from the handler (after parsing).
      parse
    };

    ParameterVisitor(dealii::ParameterHandler &prm, const Mode mode)
      : prm(prm)
      , mode(mode)
    {}

    /// A number (double, unsigned int or int).
    template <typename Number,
              typename = std::enable_if_t<std::is_arithmetic_v<Number> &&
                                          !std::is_same_v<Number, bool>>>
    void
    entry(const std::string                   &name,
          Number                              &value,
          const dealii::Patterns::PatternBase &pattern,
          const std::string                   &documentation);

    /// A comma-separated list of numbers (the pattern is a Patterns::List).
    template <typename Number>
    void
    entry(const std::string                   &name,
          std::vector<Number>                 &values,
          const dealii::Patterns::PatternBase &pattern,
          const std::string                   &documentation);

    /// A flag.
    void
    entry(const std::string &name,
          bool              &value,
          const std::string &documentation);

    /// A string.
    void
    entry(const std::string                   &name,
          std::string                         &value,
          const dealii::Patterns::PatternBase &pattern,
          const std::string                   &documentation);

    /**
     * One of a list of names, each standing for a value of @p value's
     * type (an enum): declared as a Patterns::Selection of the names.
     */
    template <typename Enum>
    void
    selection(const std::string                               &name,
              Enum                                            &value,
              const std::vector<std::pair<std::string, Enum>> &choices,
              const std::string                               &documentation)
    {
      std::vector<std::string> names;
      std::string              current;
      for (const auto &[text, choice] : choices)
        {
          names.push_back(text);
          if (choice == value)
            current = text;
        }
      const std::string chosen =
        selection_text(name, current, names, documentation);
      for (const auto &[text, choice] : choices)
        if (text == chosen)
          value = choice;
    }

    /// The sentence that documents a list of one value per direction.
    inline static const std::string per_dimension_note =
      " Give one value per space dimension, separated by commas; values "
      "past the dimension are ignored.";

    /// Whether this pass declares (else it parses).
    bool
    declaring() const
    {
      return mode == Mode::declare;
    }

    /// The handler (for entries of a form of their own, such as maps).
    dealii::ParameterHandler &
    handler()
    {
      return prm;
    }

  private:
    dealii::ParameterHandler &prm;
    const Mode                mode;

    /// selection(): declare with @p current as default, or return the
    /// parsed name (the current one when declaring).
    std::string
    selection_text(const std::string              &name,
                   const std::string              &current,
                   const std::vector<std::string> &names,
                   const std::string              &documentation);
  };
} // namespace dcmpm

#endif
