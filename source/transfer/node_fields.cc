#include <dcmpm/transfer/node_fields.h>

namespace dcmpm
{
  namespace
  {
    // The core fields in their order (see the references in the header).
    template <int dim>
    std::vector<std::unique_ptr<NodeFieldBase>>
    core_fields()
    {
      using namespace NodeFieldFlags;
      using Vector = Tensor<1, dim>;
      std::vector<std::unique_ptr<NodeFieldBase>> f;
      f.push_back(std::make_unique<NodeField<double>>("mass",
                                                      "node_mass",
                                                      particle_sum | output));
      f.push_back(
        std::make_unique<NodeField<char>>("touched", "", particle_sum));
      f.push_back(
        std::make_unique<NodeField<Vector>>("momentum", "", particle_sum));
      f.push_back(std::make_unique<NodeField<Vector>>("internal_force",
                                                      "",
                                                      particle_sum));
      f.push_back(std::make_unique<NodeField<Vector>>("velocity", "", none));
      f.push_back(
        std::make_unique<NodeField<Vector>>("external_force", "", none));
      // The grid files show u^L: the velocity the particles take at the end
      // of the step.
      f.push_back(std::make_unique<NodeField<Vector>>("lagrangian_velocity",
                                                      "node_velocity",
                                                      output));
      f.push_back(
        std::make_unique<NodeField<Vector>>("weighted_velocity", "", none));
      f.push_back(
        std::make_unique<NodeField<Vector>>("velocity_change", "", none));
      return f;
    }
  } // namespace



  template <typename T>
  void
  NodeField<T>::copy_to(double            *buffer,
                        const unsigned int stride,
                        const unsigned int offset,
                        const unsigned int n_nodes) const
  {
    for (unsigned int i = 0; i < n_nodes; ++i)
      for (unsigned int c = 0; c < Components<T>::n; ++c)
        buffer[stride * i + offset + c] =
          Components<T>::get(this->values[i], c);
  }



  template <typename T>
  void
  NodeField<T>::copy_from(const double      *buffer,
                          const unsigned int stride,
                          const unsigned int offset,
                          const unsigned int n_nodes)
  {
    for (unsigned int i = 0; i < n_nodes; ++i)
      for (unsigned int c = 0; c < Components<T>::n; ++c)
        Components<T>::set(this->values[i], c, buffer[stride * i + offset + c]);
  }



  template <int dim>
  NodeFields<dim>::NodeFields(
    std::vector<std::unique_ptr<NodeFieldBase>> &&field_list)
    : FieldList<NodeFieldBase, NodeField>(std::move(field_list))
    , mass(checked_field<double>(0))
    , touched(checked_field<char>(1))
    , momentum(checked_field<Tensor<1, dim>>(2))
    , internal_force(checked_field<Tensor<1, dim>>(3))
    , velocity(checked_field<Tensor<1, dim>>(4))
    , external_force(checked_field<Tensor<1, dim>>(5))
    , lagrangian_velocity(checked_field<Tensor<1, dim>>(6))
    , weighted_velocity(checked_field<Tensor<1, dim>>(7))
    , velocity_change(checked_field<Tensor<1, dim>>(8))
  {}



  template <int dim>
  NodeFields<dim>::NodeFields()
    : NodeFields(core_fields<dim>())
  {}



  template <int dim>
  NodeFields<dim>::NodeFields(const NodeFields<dim> &other)
    : NodeFields(other.copy_fields(true))
  {}



  template <int dim>
  void
  NodeFields<dim>::reinit(const unsigned int n_nodes)
  {
    for (const auto &field : fields)
      field->reinit(n_nodes);
  }



  template <int dim>
  unsigned int
  NodeFields<dim>::n_particle_sum_components() const
  {
    unsigned int n = 0;
    for (const auto &field : fields)
      if (field->flags & NodeFieldFlags::particle_sum)
        n += field->n_components();
    return n;
  }



  template <int dim>
  void
  NodeFields<dim>::pack_particle_sums(std::vector<double> &buffer,
                                      const unsigned int   n_nodes) const
  {
    const unsigned int stride = n_particle_sum_components();
    buffer.resize(stride * n_nodes);
    unsigned int offset = 0;
    for (const auto &field : fields)
      if (field->flags & NodeFieldFlags::particle_sum)
        {
          field->copy_to(buffer.data(), stride, offset, n_nodes);
          offset += field->n_components();
        }
  }



  template <int dim>
  void
  NodeFields<dim>::unpack_particle_sums(const std::vector<double> &buffer,
                                        const unsigned int         n_nodes)
  {
    const unsigned int stride = n_particle_sum_components();
    Assert(buffer.size() == stride * n_nodes, ExcInternalError());
    unsigned int offset = 0;
    for (const auto &field : fields)
      if (field->flags & NodeFieldFlags::particle_sum)
        {
          field->copy_from(buffer.data(), stride, offset, n_nodes);
          offset += field->n_components();
        }
  }



  template class NodeField<double>;
  template class NodeField<char>;
  template class NodeField<Tensor<1, 1>>;
  template class NodeField<Tensor<1, 2>>;
  template class NodeField<Tensor<1, 3>>;
  template class NodeFields<1>;
  template class NodeFields<2>;
  template class NodeFields<3>;
} // namespace dcmpm
