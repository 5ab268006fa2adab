#ifndef dcmpm_transfer_node_fields_h
#define dcmpm_transfer_node_fields_h

#include <dcmpm/base/field_list.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  /// What a node field takes part in (bits of NodeFieldBase::flags).
  namespace NodeFieldFlags
  {
    constexpr unsigned int none = 0;
    /**
     * A sum over particles built by P2G: in a parallel run each process
     * holds its own particles' part at the nodes it shares, and the
     * exchange after P2G adds the parts up (for a flag: the logical or).
     */
    constexpr unsigned int particle_sum = 1;
    /// Written into the grid VTU files (under NodeFieldBase::output_name).
    constexpr unsigned int output = 2;
  } // namespace NodeFieldFlags


  /**
   * One named per-node array of NodeFields, type-erased so that the reset,
   * the parallel exchange and the grid output loop over a list. Every call
   * covers all nodes: one virtual call per field, not per node.
   */
  class NodeFieldBase : public FieldBase<NodeFieldBase>
  {
  public:
    NodeFieldBase(const std::string &name,
                  const std::string &output_name,
                  const unsigned int flags)
      : FieldBase<NodeFieldBase>(name, flags)
      , output_name(output_name)
    {}

    /// Size for @p n_nodes nodes, every value zero.
    virtual void
    reinit(const unsigned int n_nodes) = 0;

    /**
     * Copy the values of the first @p n_nodes nodes into @p buffer: node i's
     * component c at buffer[stride * i + offset + c].
     */
    virtual void
    copy_to(double            *buffer,
            const unsigned int stride,
            const unsigned int offset,
            const unsigned int n_nodes) const = 0;

    /// The opposite of copy_to() (a flag is set where the value is > 0).
    virtual void
    copy_from(const double      *buffer,
              const unsigned int stride,
              const unsigned int offset,
              const unsigned int n_nodes) = 0;

    /// The name in the grid files (NodeFieldFlags::output); a vector gets
    /// one scalar per component, NAME_x, NAME_y, NAME_z.
    const std::string output_name;
  };


  /// A NodeFieldBase of values of type @p T: double, char (a flag) or
  /// Tensor<1, dim>.
  template <typename T>
  class NodeField : public TypedField<T, NodeFieldBase>
  {
  public:
    using TypedField<T, NodeFieldBase>::TypedField;

    std::unique_ptr<NodeFieldBase>
    clone() const override
    {
      return std::make_unique<NodeField<T>>(*this);
    }

    std::unique_ptr<NodeFieldBase>
    clone_empty() const override
    {
      return std::make_unique<NodeField<T>>(this->name,
                                            this->output_name,
                                            this->flags);
    }

    void
    reinit(const unsigned int n_nodes) override
    {
      this->values.assign(n_nodes, T());
    }

    void
    copy_to(double            *buffer,
            const unsigned int stride,
            const unsigned int offset,
            const unsigned int n_nodes) const override;

    void
    copy_from(const double      *buffer,
              const unsigned int stride,
              const unsigned int offset,
              const unsigned int n_nodes) override;
  };


  /**
   * The quantities a time step keeps at the mesh nodes, one entry per node
   * (Q1 degree of freedom), as a list of named fields: the core fields
   * below (plain arrays for the inner loops) and any a later capability
   * declares with declare_field() (a temperature, a second velocity
   * field). reinit(), the exchange of P2G sums between processes and the
   * grid output loop over the list.
   */
  template <int dim>
  class NodeFields : public FieldList<NodeFieldBase, NodeField>
  {
  public:
    /// The core fields, no nodes.
    NodeFields();

    /// A deep copy.
    NodeFields(const NodeFields<dim> &other);

    NodeFields<dim> &
    operator=(const NodeFields<dim> &other) = delete;

    /// Lumped node mass m_i (eq. 7).
    std::vector<double> &mass;
    /// 1 for the nodes of cells that hold particles (the only nodes a step
    /// has to look at), 0 elsewhere.
    std::vector<char> &touched;
    /// Node momentum sum_p m_p u_p S_i(x_p) (right side of eq. 13).
    std::vector<Tensor<1, dim>> &momentum;
    /// Internal force f_l = -sum_p v_p sigma_p grad S_l (eq. 5); after
    /// the DCA the distributed force sum_l C_li f_l (eq. 18).
    std::vector<Tensor<1, dim>> &internal_force;
    /// Node velocity u_i^n (eq. 13), after the velocity conditions.
    std::vector<Tensor<1, dim>> &velocity;
    /// External (body) force m_i b(x_i, t); never distributed.
    std::vector<Tensor<1, dim>> &external_force;
    /// Lagrangian velocity u_i^L (eq. 9), after the velocity conditions.
    std::vector<Tensor<1, dim>> &lagrangian_velocity;
    /// DC-weighted Lagrangian velocity sum_i C_li u_i^L (eq. 29).
    std::vector<Tensor<1, dim>> &weighted_velocity;
    /// du = u^L - u^n, for the energy bookkeeping.
    std::vector<Tensor<1, dim>> &velocity_change;

    /**
     * Add a field named @p name of type @p T (double, char or
     * Tensor<1, dim>) taking part in what @p flags (NodeFieldFlags) says,
     * written to the grid files as @p output_name. Returns its index for
     * field(). Call reinit() afterwards to size it.
     */
    template <typename T>
    unsigned int
    declare_field(const std::string &name,
                  const unsigned int flags,
                  const std::string &output_name = "");

    /// Size every field for @p n_nodes nodes and set it to zero.
    void
    reinit(const unsigned int n_nodes);

    /// Numbers per node of the fields flagged NodeFieldFlags::particle_sum.
    unsigned int
    n_particle_sum_components() const;

    /**
     * Copy the particle_sum fields of the first @p n_nodes nodes into
     * @p buffer, n_particle_sum_components() per node (in field order), or
     * back from it: the layout of the parallel exchange after P2G.
     */
    void
    pack_particle_sums(std::vector<double> &buffer,
                       const unsigned int   n_nodes) const;

    /// See pack_particle_sums().
    void
    unpack_particle_sums(const std::vector<double> &buffer,
                         const unsigned int         n_nodes);

  private:
    explicit NodeFields(std::vector<std::unique_ptr<NodeFieldBase>> &&fields);
  };



  template <int dim>
  template <typename T>
  unsigned int
  NodeFields<dim>::declare_field(const std::string &name,
                                 const unsigned int flags,
                                 const std::string &output_name)
  {
    AssertThrow(this->field_index(name) == numbers::invalid_unsigned_int,
                ExcMessage("Two node fields are named '" + name + "'."));
    fields.push_back(std::make_unique<NodeField<T>>(name, output_name, flags));
    return fields.size() - 1;
  }
} // namespace dcmpm

#endif
