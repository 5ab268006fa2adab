#ifndef dcmpm_particles_particle_store_h
#define dcmpm_particles_particle_store_h

#include <dcmpm/base/field_list.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;

  /// How a particle field is shown in VTU files and particle tables.
  enum class FieldKind
  {
    /// One number (double).
    scalar,
    /// dim components (Tensor<1, dim> or Point<dim>).
    vector,
    /// A SymmetricTensor<2, dim>: a full tensor in VTU files (so that
    /// ParaView shows it as one), the upper triangle in tables.
    symmetric_tensor,
    /// A Tensor<2, dim>.
    tensor,
    /// An unsigned integer (cell, body, id).
    index
  };

  /// What a particle field takes part in (bits of ParticleField::flags).
  namespace FieldFlags
  {
    /// Nothing but sorting and removal.
    constexpr unsigned int none = 0;
    /// The particle's state: carried to other processes (migration, load
    /// balancing) and into checkpoints.
    constexpr unsigned int persistent = 1;
    /// Written into the particle VTU files.
    constexpr unsigned int vtu = 2;
    /// Written into the particle tables (CSV).
    constexpr unsigned int table = 4;
    /// Both outputs.
    constexpr unsigned int output = vtu | table;
  } // namespace FieldFlags


  /**
   * One named per-particle array of a ParticleStore, type-erased so that
   * the store can sort, remove, pack, unpack and write every field with one
   * loop over its list.
   */
  class ParticleFieldBase : public FieldBase<ParticleFieldBase>
  {
  public:
    ParticleFieldBase(const std::string &name,
                      const FieldKind    kind,
                      const unsigned int flags)
      : FieldBase<ParticleFieldBase>(name, flags)
      , kind(kind)
    {}

    /// Append the field's initial value.
    virtual void
    push_initial() = 0;

    /// Replace the values by those at new_to_old[0], new_to_old[1], ...
    virtual void
    gather(const std::vector<unsigned int> &new_to_old) = 0;

    /// Exchange the values with @p other (a field of the same type).
    virtual void
    swap(ParticleFieldBase &other) = 0;

    /// Append the raw bytes of particle @p p's value.
    virtual void
    pack(const unsigned int p, std::vector<char> &buffer) const = 0;

    /// Append a value read from @p buffer at @p position (advanced).
    virtual void
    unpack(const std::vector<char> &buffer, std::size_t &position) = 0;

    /// Bytes per particle.
    virtual std::size_t
    value_size() const = 0;

    /// How the field is written.
    const FieldKind kind;
  };


  /// A ParticleFieldBase holding values of type @p T (trivially copyable).
  template <typename T>
  class ParticleField : public TypedField<T, ParticleFieldBase>
  {
  public:
    ParticleField(const std::string &name,
                  const FieldKind    kind,
                  const unsigned int flags,
                  const T           &initial)
      : TypedField<T, ParticleFieldBase>(name, kind, flags)
      , initial(initial)
    {}

    std::unique_ptr<ParticleFieldBase>
    clone() const override
    {
      return std::make_unique<ParticleField<T>>(*this);
    }

    std::unique_ptr<ParticleFieldBase>
    clone_empty() const override
    {
      return std::make_unique<ParticleField<T>>(this->name,
                                                this->kind,
                                                this->flags,
                                                initial);
    }

    void
    push_initial() override
    {
      this->values.push_back(initial);
    }

    void
    gather(const std::vector<unsigned int> &new_to_old) override
    {
      std::vector<T> sorted(new_to_old.size());
      for (unsigned int k = 0; k < new_to_old.size(); ++k)
        sorted[k] = this->values[new_to_old[k]];
      this->values.swap(sorted);
    }

    void
    swap(ParticleFieldBase &other) override
    {
      this->values.swap(dynamic_cast<ParticleField<T> &>(other).values);
    }

    void
    pack(const unsigned int p, std::vector<char> &buffer) const override
    {
      const char *bytes = reinterpret_cast<const char *>(&this->values[p]);
      buffer.insert(buffer.end(), bytes, bytes + sizeof(T));
    }

    void
    unpack(const std::vector<char> &buffer, std::size_t &position) override
    {
      Assert(position + sizeof(T) <= buffer.size(), ExcInternalError());
      T value;
      std::memcpy(reinterpret_cast<char *>(&value),
                  buffer.data() + position,
                  sizeof(T));
      position += sizeof(T);
      this->values.push_back(value);
    }

    std::size_t
    value_size() const override
    {
      return sizeof(T);
    }

    /// The value of a new particle.
    const T initial;
  };



  /**
   * The particles a loop visits: all @p n_all particles of the store, or the
   * indices in @p subset (one velocity field's particles) where it is not
   * nullptr. Index it as the loop counts, k = 0 ... size() - 1.
   */
  class ParticleSelection
  {
  public:
    ParticleSelection(const std::vector<unsigned int> *subset,
                      const unsigned int               n_all)
      : subset(subset)
      , n(subset != nullptr ? subset->size() : n_all)
    {}

    /// The number of particles visited.
    unsigned int
    size() const
    {
      return n;
    }

    /// The index in the store of the @p k-th particle visited.
    unsigned int
    operator[](const unsigned int k) const
    {
      return subset != nullptr ? (*subset)[k] : k;
    }

  private:
    const std::vector<unsigned int> *subset;
    unsigned int                     n;
  };



  /**
   * dcmpm's particle handler: the material points as a structure of arrays,
   * kept sorted by cell so that the particles of a cell are contiguous and
   * the P2G and G2P loops walk memory in order.
   *
   * Every per-particle array is a named field in one list: the core fields
   * below (accessible as plain arrays for the inner loops) and the fields
   * that material models declare with declare_field(). Sorting, removal,
   * migration, load balancing, checkpoints and output loop over that list,
   * so a new field is one declaration.
   *
   * Each particle keeps its cell (active cell index) and its reference
   * coordinates in that cell, so the shape functions are evaluated without
   * searching. relocate() finds the new cell after a move, looking at the
   * old cell and its neighbours first.
   */
  template <int dim>
  class ParticleStore : public FieldList<ParticleFieldBase, ParticleField>
  {
  public:
    /// The core fields, no particles.
    ParticleStore();

    /// A deep copy (fields and values).
    ParticleStore(const ParticleStore<dim> &other);

    /**
     * Take the values of @p other, which must have the same fields (a
     * store made by empty_copy() of this one, or its copy).
     */
    ParticleStore<dim> &
    operator=(ParticleStore<dim> &&other);

    ParticleStore<dim> &
    operator=(const ParticleStore<dim> &other) = delete;

    /// A store with the same fields and no particles.
    ParticleStore<dim>
    empty_copy() const;

    /// Current position x_p.
    std::vector<Point<dim>> &position;
    /// Reference coordinates of x_p in its cell.
    std::vector<Point<dim>> &reference_position;
    /// Velocity u_p.
    std::vector<Tensor<1, dim>> &velocity;
    /// Cauchy stress sigma_p.
    std::vector<SymmetricTensor<2, dim>> &stress;
    /// Hoop stress sigma_thetatheta of an axisymmetric run (zero otherwise;
    /// written to the output only in axisymmetric runs, see set_output()).
    std::vector<double> &hoop_stress;
    /// Mass m_p (fixed).
    std::vector<double> &mass;
    /// Material volume v_p (the paper's v_p: volume fraction times region
    /// volume), updated with det(I + dt L_p) every step.
    std::vector<double> &volume;
    /// Which body (and so which material) the particle belongs to.
    std::vector<unsigned int> &body;
    /// A number that stays with the particle through sorting and removal.
    std::vector<unsigned int> &id;
    /// Deformation gradient F_p, accumulated as (I + dt L_p) F_p.
    std::vector<Tensor<2, dim>> &deformation_gradient;
    /// Strain energy of the particle: the accumulated stress power
    /// (the paper's m_p u_p of eq. 30).
    std::vector<double> &strain_energy;
    /// Active cell index of the cell holding the particle (not packed: the
    /// receiver sets it).
    std::vector<unsigned int> &cell;

    /**
     * Add a field named @p name (unique) whose new particles start with
     * @p initial, taking part in what @p flags (FieldFlags) says. Existing
     * particles get @p initial too. Returns the field's index for field();
     * a field of that name and type that exists already is not declared
     * again (bodies of one model share its fields). @p T is one of double,
     * unsigned int, Point<dim>, Tensor<1, dim>, Tensor<2, dim>,
     * SymmetricTensor<2, dim>.
     */
    template <typename T>
    unsigned int
    declare_field(const std::string &name,
                  const FieldKind    kind,
                  const unsigned int flags,
                  const T           &initial = T());

    /// Write field @p name into the output files or not.
    void
    set_output(const std::string &name, const bool output);

    /// Number of particles.
    unsigned int
    size() const
    {
      return position.size();
    }

    /**
     * Append one particle; every other field takes its initial value and
     * the id its index. Call sort_by_cell() after adding.
     */
    void
    add(const Point<dim>     &x,
        const Point<dim>     &xi,
        const unsigned int    cell_index,
        const Tensor<1, dim> &u,
        const double          m,
        const double          v,
        const unsigned int    body_index);

    /**
     * Reorder all arrays so that particles are sorted by cell (a stable
     * counting sort) and fill cell_offsets: the particles of cell c are
     * cell_offsets[c] ... cell_offsets[c+1]-1.
     */
    void
    sort_by_cell(const unsigned int n_cells);

    /// See sort_by_cell().
    std::vector<unsigned int> cell_offsets;

    /**
     * After positions changed, find each particle's cell and reference
     * coordinates. Particles that left the mesh are collected in
     * @p outside (indices before any removal) and their cell is set to
     * numbers::invalid_unsigned_int. Returns whether any particle changed
     * cell.
     */
    bool
    relocate(const BackgroundGrid<dim> &grid,
             std::vector<unsigned int> &outside);

    /// Remove the particles whose indices are in @p indices (sorted).
    void
    remove(const std::vector<unsigned int> &indices);

    /// Append the persistent fields of particle @p p to @p buffer, for
    /// moving it to another process or into a checkpoint.
    void
    pack(const unsigned int p, std::vector<char> &buffer) const;

    /// Add a particle in cell @p cell_index from the bytes at @p position
    /// of @p buffer written by pack(); advances @p position.
    void
    unpack(const std::vector<char> &buffer,
           std::size_t             &position,
           const unsigned int       cell_index);

    /// Append the particles of cell @p c (pack() each) to @p buffer: what
    /// travels with a cell when the mesh is repartitioned or saved.
    void
    pack_cell(const unsigned int c, std::vector<char> &buffer) const;

    /// Add every particle packed in @p buffer from @p position on to cell
    /// @p cell_index (the opposite of pack_cell()).
    void
    unpack_cell(const std::vector<char> &buffer,
                std::size_t              position,
                const unsigned int       cell_index);

    /// Remove every particle.
    void
    clear();

    /// Bytes stored per particle: the sum over the fields.
    std::size_t
    bytes_per_particle() const;

  private:
    /// Build the store from a field list (the references bind to it).
    explicit ParticleStore(
      std::vector<std::unique_ptr<ParticleFieldBase>> &&fields);

    /// Replace every array by its entries new_to_old[0], new_to_old[1], ...
    void
    gather(const std::vector<unsigned int> &new_to_old);

    std::vector<unsigned int> order;
  };



  template <int dim>
  template <typename T>
  unsigned int
  ParticleStore<dim>::declare_field(const std::string &name,
                                    const FieldKind    kind,
                                    const unsigned int flags,
                                    const T           &initial)
  {
    // Several bodies of one model declare its fields once each.
    const unsigned int existing = field_index(name);
    if (existing != numbers::invalid_unsigned_int)
      {
        AssertThrow(dynamic_cast<const ParticleField<T> *>(
                      fields[existing].get()) != nullptr,
                    ExcMessage("Two particle fields of different types are "
                               "named '" +
                               name + "'."));
        return existing;
      }
    auto field = std::make_unique<ParticleField<T>>(name, kind, flags, initial);
    field->values.assign(size(), initial);
    fields.push_back(std::move(field));
    return fields.size() - 1;
  }
} // namespace dcmpm

#endif
