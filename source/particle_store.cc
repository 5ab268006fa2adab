#include <dcmpm/background_grid.h>
#include <dcmpm/particle_store.h>

#include <deal.II/base/numbers.h>

#include <algorithm>
#include <cstring>

namespace dcmpm
{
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
    position.push_back(x);
    reference_position.push_back(xi);
    velocity.push_back(u);
    mass.push_back(m);
    volume.push_back(v);
    stress.emplace_back();
    hoop_stress.push_back(0.0);
    deformation_gradient.push_back(unit_symmetric_tensor<dim>());
    strain_energy.push_back(0.0);
    cell.push_back(cell_index);
    body.push_back(body_index);
    id.push_back(id.size());
  }



  template <int dim>
  template <typename T>
  void
  ParticleStore<dim>::permute(std::vector<T>                  &array,
                              const std::vector<unsigned int> &new_to_old)
  {
    std::vector<T> sorted(new_to_old.size());
    for (unsigned int k = 0; k < new_to_old.size(); ++k)
      sorted[k] = array[new_to_old[k]];
    array.swap(sorted);
  }



  template <int dim>
  void
  ParticleStore<dim>::gather(const std::vector<unsigned int> &new_to_old)
  {
    permute(position, new_to_old);
    permute(reference_position, new_to_old);
    permute(velocity, new_to_old);
    permute(mass, new_to_old);
    permute(volume, new_to_old);
    permute(stress, new_to_old);
    permute(hoop_stress, new_to_old);
    permute(deformation_gradient, new_to_old);
    permute(strain_energy, new_to_old);
    permute(cell, new_to_old);
    permute(body, new_to_old);
    permute(id, new_to_old);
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



  namespace
  {
    // Raw bytes of trivially copyable values (points, tensors, numbers).
    template <typename T>
    void
    append(std::vector<char> &buffer, const T &value)
    {
      const char *bytes = reinterpret_cast<const char *>(&value);
      buffer.insert(buffer.end(), bytes, bytes + sizeof(T));
    }

    template <typename T>
    T
    extract(const std::vector<char> &buffer, std::size_t &position)
    {
      Assert(position + sizeof(T) <= buffer.size(), ExcInternalError());
      T value;
      std::memcpy(reinterpret_cast<char *>(&value),
                  buffer.data() + position,
                  sizeof(T));
      position += sizeof(T);
      return value;
    }
  } // namespace



  template <int dim>
  void
  ParticleStore<dim>::pack(const unsigned int p,
                           std::vector<char> &buffer) const
  {
    append(buffer, position[p]);
    append(buffer, reference_position[p]);
    append(buffer, velocity[p]);
    append(buffer, mass[p]);
    append(buffer, volume[p]);
    append(buffer, stress[p]);
    append(buffer, hoop_stress[p]);
    append(buffer, deformation_gradient[p]);
    append(buffer, strain_energy[p]);
    append(buffer, body[p]);
    append(buffer, id[p]);
  }



  template <int dim>
  void
  ParticleStore<dim>::unpack(const std::vector<char> &buffer,
                             std::size_t             &offset,
                             const unsigned int       cell_index)
  {
    position.push_back(extract<Point<dim>>(buffer, offset));
    reference_position.push_back(extract<Point<dim>>(buffer, offset));
    velocity.push_back(extract<Tensor<1, dim>>(buffer, offset));
    mass.push_back(extract<double>(buffer, offset));
    volume.push_back(extract<double>(buffer, offset));
    stress.push_back(extract<SymmetricTensor<2, dim>>(buffer, offset));
    hoop_stress.push_back(extract<double>(buffer, offset));
    deformation_gradient.push_back(extract<Tensor<2, dim>>(buffer, offset));
    strain_energy.push_back(extract<double>(buffer, offset));
    body.push_back(extract<unsigned int>(buffer, offset));
    id.push_back(extract<unsigned int>(buffer, offset));
    cell.push_back(cell_index);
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



  template class ParticleStore<1>;
  template class ParticleStore<2>;
  template class ParticleStore<3>;
} // namespace dcmpm
