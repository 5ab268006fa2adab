#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/numbers.h>

#include <algorithm>

namespace dcmpm
{
  namespace
  {
    // The core fields in their order (see the references in the header).
    template <int dim>
    std::vector<std::unique_ptr<ParticleFieldBase>>
    core_fields()
    {
      using namespace FieldFlags;
      std::vector<std::unique_ptr<ParticleFieldBase>> fields;
      const auto add = [&fields](auto              *type,
                                 const char        *name,
                                 const FieldKind    kind,
                                 const unsigned int flags,
                                 const auto        &initial) {
        using T = std::remove_pointer_t<decltype(type)>;
        fields.push_back(
          std::make_unique<ParticleField<T>>(name, kind, flags, T(initial)));
      };
      add((Point<dim> *)nullptr,
          "position",
          FieldKind::vector,
          persistent,
          Point<dim>());
      add((Point<dim> *)nullptr,
          "reference_position",
          FieldKind::vector,
          persistent,
          Point<dim>());
      add((Tensor<1, dim> *)nullptr,
          "velocity",
          FieldKind::vector,
          persistent | output,
          Tensor<1, dim>());
      add((SymmetricTensor<2, dim> *)nullptr,
          "stress",
          FieldKind::symmetric_tensor,
          persistent | output,
          SymmetricTensor<2, dim>());
      add((double *)nullptr, "hoop_stress", FieldKind::scalar, persistent, 0.0);
      add((double *)nullptr,
          "mass",
          FieldKind::scalar,
          persistent | output,
          0.0);
      add((double *)nullptr,
          "volume",
          FieldKind::scalar,
          persistent | output,
          0.0);
      add((unsigned int *)nullptr,
          "body",
          FieldKind::index,
          persistent | output,
          0u);
      add((unsigned int *)nullptr,
          "id",
          FieldKind::index,
          persistent | output,
          0u);
      add((Tensor<2, dim> *)nullptr,
          "deformation_gradient",
          FieldKind::tensor,
          persistent,
          Tensor<2, dim>(unit_symmetric_tensor<dim>()));
      add((double *)nullptr,
          "strain_energy",
          FieldKind::scalar,
          persistent | table,
          0.0);
      add((unsigned int *)nullptr, "cell", FieldKind::index, none, 0u);
      return fields;
    }
  } // namespace



  template <int dim>
  ParticleStore<dim>::ParticleStore(
    std::vector<std::unique_ptr<ParticleFieldBase>> &&field_list)
    : FieldList<ParticleFieldBase, ParticleField>(std::move(field_list))
    , position(checked_field<Point<dim>>(0))
    , reference_position(checked_field<Point<dim>>(1))
    , velocity(checked_field<Tensor<1, dim>>(2))
    , stress(checked_field<SymmetricTensor<2, dim>>(3))
    , hoop_stress(checked_field<double>(4))
    , mass(checked_field<double>(5))
    , volume(checked_field<double>(6))
    , body(checked_field<unsigned int>(7))
    , id(checked_field<unsigned int>(8))
    , deformation_gradient(checked_field<Tensor<2, dim>>(9))
    , strain_energy(checked_field<double>(10))
    , cell(checked_field<unsigned int>(11))
  {}



  template <int dim>
  ParticleStore<dim>::ParticleStore()
    : ParticleStore(core_fields<dim>())
  {}



  template <int dim>
  ParticleStore<dim>::ParticleStore(const ParticleStore<dim> &other)
    : ParticleStore(other.copy_fields(true))
  {
    cell_offsets = other.cell_offsets;
  }



  template <int dim>
  ParticleStore<dim>
  ParticleStore<dim>::empty_copy() const
  {
    return ParticleStore<dim>(copy_fields(false));
  }



  template <int dim>
  ParticleStore<dim> &
  ParticleStore<dim>::operator=(ParticleStore<dim> &&other)
  {
    AssertThrow(other.fields.size() == fields.size(),
                ExcMessage("Particle stores with different fields."));
    for (unsigned int f = 0; f < fields.size(); ++f)
      {
        AssertThrow(other.fields[f]->name == fields[f]->name,
                    ExcMessage("Particle stores with different fields."));
        fields[f]->swap(*other.fields[f]);
      }
    cell_offsets.swap(other.cell_offsets);
    return *this;
  }



  template <int dim>
  void
  ParticleStore<dim>::set_output(const std::string &name, const bool output)
  {
    const unsigned int f = field_index(name);
    AssertThrow(f != numbers::invalid_unsigned_int,
                ExcMessage("No particle field named '" + name + "'."));
    if (output)
      fields[f]->flags |= FieldFlags::output;
    else
      fields[f]->flags &= ~FieldFlags::output;
  }



  template <int dim>
  void
  ParticleStore<dim>::add(const Point<dim>     &x,
                          const Point<dim>     &xi,
                          const unsigned int    cell_index,
                          const Tensor<1, dim> &u,
                          const double          m,
                          const double          v,
                          const unsigned int    body_index)
  {
    const unsigned int index = size();
    for (const auto &field : fields)
      field->push_initial();
    position.back()           = x;
    reference_position.back() = xi;
    velocity.back()           = u;
    mass.back()               = m;
    volume.back()             = v;
    cell.back()               = cell_index;
    body.back()               = body_index;
    id.back()                 = index;
  }



  template <int dim>
  void
  ParticleStore<dim>::gather(const std::vector<unsigned int> &new_to_old)
  {
    for (const auto &field : fields)
      field->gather(new_to_old);
  }



  template <int dim>
  void
  ParticleStore<dim>::sort_by_cell(const unsigned int n_cells)
  {
    const unsigned int n = size();
    cell_offsets.assign(n_cells + 1, 0);
    for (unsigned int p = 0; p < n; ++p)
      ++cell_offsets[cell[p] + 1];
    for (unsigned int c = 0; c < n_cells; ++c)
      cell_offsets[c + 1] += cell_offsets[c];

    // Already sorted (the common case: few particles change cell)?
    bool sorted = true;
    for (unsigned int p = 1; p < n && sorted; ++p)
      sorted = (cell[p - 1] <= cell[p]);
    if (sorted)
      return;

    order.resize(n);
    std::vector<unsigned int> next(cell_offsets.begin(),
                                   cell_offsets.end() - 1);
    for (unsigned int p = 0; p < n; ++p)
      order[next[cell[p]]++] = p;

    gather(order);
  }



  template <int dim>
  bool
  ParticleStore<dim>::relocate(const BackgroundGrid<dim> &grid,
                               std::vector<unsigned int> &outside)
  {
    outside.clear();
    bool changed = false;
    for (unsigned int p = 0; p < size(); ++p)
      {
        const unsigned int old_cell = cell[p];
        // Most particles stay in their cell: try it before anything else.
        if (grid.reference_point(old_cell, position[p], reference_position[p]))
          continue;
        unsigned int new_cell = numbers::invalid_unsigned_int;
        if (grid.locate(position[p], old_cell, new_cell, reference_position[p]))
          {
            cell[p] = new_cell;
            changed = true;
          }
        else
          {
            outside.push_back(p);
            cell[p] = numbers::invalid_unsigned_int;
            changed = true;
          }
      }
    return changed;
  }



  template <int dim>
  void
  ParticleStore<dim>::pack(const unsigned int p,
                           std::vector<char> &buffer) const
  {
    for (const auto &field : fields)
      if (field->flags & FieldFlags::persistent)
        field->pack(p, buffer);
  }



  template <int dim>
  void
  ParticleStore<dim>::unpack(const std::vector<char> &buffer,
                             std::size_t             &offset,
                             const unsigned int       cell_index)
  {
    for (const auto &field : fields)
      if (field->flags & FieldFlags::persistent)
        field->unpack(buffer, offset);
      else
        field->push_initial();
    cell.back() = cell_index;
  }



  template <int dim>
  void
  ParticleStore<dim>::pack_cell(const unsigned int c,
                                std::vector<char> &buffer) const
  {
    for (unsigned int p = cell_offsets[c]; p < cell_offsets[c + 1]; ++p)
      pack(p, buffer);
  }



  template <int dim>
  void
  ParticleStore<dim>::unpack_cell(const std::vector<char> &buffer,
                                  std::size_t              position,
                                  const unsigned int       cell_index)
  {
    while (position < buffer.size())
      unpack(buffer, position, cell_index);
  }



  template <int dim>
  void
  ParticleStore<dim>::clear()
  {
    gather({});
  }



  template <int dim>
  std::size_t
  ParticleStore<dim>::bytes_per_particle() const
  {
    std::size_t bytes = 0;
    for (const auto &field : fields)
      bytes += field->value_size();
    return bytes;
  }



  template <int dim>
  void
  ParticleStore<dim>::remove(const std::vector<unsigned int> &indices)
  {
    if (indices.empty())
      return;
    std::vector<unsigned int> keep;
    keep.reserve(size() - indices.size());
    unsigned int k = 0;
    for (unsigned int p = 0; p < size(); ++p)
      {
        if (k < indices.size() && indices[k] == p)
          {
            ++k;
            continue;
          }
        keep.push_back(p);
      }
    gather(keep);
  }



  template class ParticleField<double>;
  template class ParticleField<unsigned int>;
#define DCMPM_INSTANTIATE(dim)                           \
  template class ParticleField<Point<dim>>;              \
  template class ParticleField<Tensor<1, dim>>;          \
  template class ParticleField<Tensor<2, dim>>;          \
  template class ParticleField<SymmetricTensor<2, dim>>; \
  template class ParticleStore<dim>;
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
