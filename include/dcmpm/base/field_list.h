#ifndef dcmpm_base_field_list_h
#define dcmpm_base_field_list_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dcmpm
{
  /**
   * The numbers in one value of a particle or node field, for the loops
   * that write, exchange or copy fields without knowing their types:
   * Components<T>::n per value, get() and set() of number c. Numbers,
   * flags and indices have one; a vector (Tensor<1, dim>, Point<dim>) has
   * dim; a rank-2 tensor (Tensor<2, dim>, SymmetricTensor<2, dim>) has all
   * dim^2 entries, row by row.
   */
  template <typename T>
  struct Components
  {
    static_assert(T::rank == 1 || T::rank == 2,
                  "Fields hold numbers, vectors or rank-2 tensors.");
    static constexpr unsigned int dim = T::dimension;
    static constexpr unsigned int n   = (T::rank == 1 ? dim : dim * dim);

    static double
    get(const T &value, const unsigned int c)
    {
      if constexpr (T::rank == 1)
        return value[c];
      else
        return value[c / dim][c % dim];
    }

    static void
    set(T &value, const unsigned int c, const double number)
    {
      if constexpr (T::rank == 1)
        value[c] = number;
      else
        value[c / dim][c % dim] = number;
    }
  };

  /// One number (double, unsigned int, or char as a flag).
  template <typename T>
  struct ScalarComponents
  {
    static constexpr unsigned int n = 1;

    static double
    get(const T &value, const unsigned int)
    {
      return value;
    }

    static void
    set(T &value, const unsigned int, const double number)
    {
      value = static_cast<T>(number);
    }
  };

  template <>
  struct Components<double> : ScalarComponents<double>
  {};

  template <>
  struct Components<unsigned int> : ScalarComponents<unsigned int>
  {};

  /// A flag: set where the number is positive (the logical or of flags
  /// added up over processes).
  template <>
  struct Components<char> : ScalarComponents<char>
  {
    static void
    set(char &value, const unsigned int, const double number)
    {
      value = (number > 0);
    }
  };



  /**
   * What every particle or node field is: a name, flags (FieldFlags or
   * NodeFieldFlags bits) and one value of n_components() numbers per
   * particle or node. @p Self is the derived base (ParticleFieldBase or
   * NodeFieldBase) that the copies are of.
   */
  template <typename Self>
  class FieldBase
  {
  public:
    FieldBase(const std::string &name, const unsigned int flags)
      : name(name)
      , flags(flags)
    {}

    virtual ~FieldBase() = default;

    /// A copy with the same values.
    virtual std::unique_ptr<Self>
    clone() const = 0;

    /// A copy with no values.
    virtual std::unique_ptr<Self>
    clone_empty() const = 0;

    /// Number of values (particles or nodes).
    virtual std::size_t
    size() const = 0;

    /// Numbers in one value (dim for a vector, dim^2 for a tensor).
    virtual unsigned int
    n_components() const = 0;

    /// Number @p c of value @p i, as a double; symmetric tensors count all
    /// dim^2 entries (row by row).
    virtual double
    component(const unsigned int i, const unsigned int c) const = 0;

    /// The name in code, output files and messages.
    const std::string name;
    /// What the field takes part in.
    unsigned int flags;
  };



  /**
   * The typed part that the particle and node fields share: @p Base (a
   * ParticleFieldBase or NodeFieldBase) with a std::vector<T> of values.
   */
  template <typename T, typename Base>
  class TypedField : public Base
  {
  public:
    using Base::Base;

    std::size_t
    size() const override
    {
      return values.size();
    }

    unsigned int
    n_components() const override
    {
      return Components<T>::n;
    }

    double
    component(const unsigned int i, const unsigned int c) const override
    {
      return Components<T>::get(values[i], c);
    }

    /// One value per particle or node.
    std::vector<T> values;
  };



  /**
   * The named fields of a ParticleStore or of NodeFields: a list of
   * type-erased fields (@p Base, with a member `name`) whose values are
   * reached by index as the typed arrays of @p TypedField<T>::values.
   */
  template <typename Base, template <typename> class TypedField>
  class FieldList
  {
  public:
    /// The values of field @p index of type @p T.
    template <typename T>
    std::vector<T> &
    field(const unsigned int index)
    {
      AssertIndexRange(index, fields.size());
      return static_cast<TypedField<T> &>(*fields[index]).values;
    }

    /// The values of field @p index of type @p T.
    template <typename T>
    const std::vector<T> &
    field(const unsigned int index) const
    {
      AssertIndexRange(index, fields.size());
      return static_cast<const TypedField<T> &>(*fields[index]).values;
    }

    /// The index of the field named @p name, numbers::invalid_unsigned_int
    /// if there is none.
    unsigned int
    field_index(const std::string &name) const
    {
      for (unsigned int f = 0; f < fields.size(); ++f)
        if (fields[f]->name == name)
          return f;
      return dealii::numbers::invalid_unsigned_int;
    }

    /// Every field, in declaration order.
    const std::vector<std::unique_ptr<Base>> &
    field_list() const
    {
      return fields;
    }

  protected:
    explicit FieldList(std::vector<std::unique_ptr<Base>> &&fields)
      : fields(std::move(fields))
    {}

    /// The values of field @p index, checked to be of type @p T (for
    /// binding the core fields' references).
    template <typename T>
    std::vector<T> &
    checked_field(const unsigned int index)
    {
      return dynamic_cast<TypedField<T> &>(*fields[index]).values;
    }

    /// Copies of every field, with or without their values.
    std::vector<std::unique_ptr<Base>>
    copy_fields(const bool with_values) const
    {
      std::vector<std::unique_ptr<Base>> copy;
      for (const auto &f : fields)
        copy.push_back(with_values ? f->clone() : f->clone_empty());
      return copy;
    }

    std::vector<std::unique_ptr<Base>> fields;
  };
} // namespace dcmpm

#endif
