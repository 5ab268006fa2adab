#include <dcmpm/grid/background_grid.h>
#include <dcmpm/output/hdf5_output.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>

namespace dcmpm
{
  namespace Hdf5Output
  {
    namespace
    {
      const char *axes = "xyz";

      // The particles as patches of one vertex each: what deal.II's
      // filter and HDF5 writer take (as Particles::DataOut does).
      template <int dim>
      class ParticlePatches : public DataOutInterface<0, dim>
      {
      public:
        explicit ParticlePatches(const ParticleStore<dim> &particles)
        {
          // The columns: every output field, a vector as one range of dim
          // components, a tensor as scalars per component.
          std::vector<std::pair<const ParticleFieldBase *, unsigned int>>
            columns;
          for (const auto &field : particles.field_list())
            if (field->flags & FieldFlags::vtu)
              switch (field->kind)
                {
                  case FieldKind::vector:
                    ranges.emplace_back(
                      names.size(),
                      names.size() + dim - 1,
                      field->name,
                      DataComponentInterpretation::component_is_part_of_vector);
                    for (unsigned int d = 0; d < dim; ++d)
                      {
                        names.push_back(field->name);
                        columns.emplace_back(field.get(), d);
                      }
                    break;
                  case FieldKind::symmetric_tensor:
                  case FieldKind::tensor:
                    for (unsigned int a = 0; a < dim; ++a)
                      for (unsigned int b = 0; b < dim; ++b)
                        {
                          names.push_back(field->name + '_' + axes[a] +
                                          axes[b]);
                          columns.emplace_back(field.get(), a * dim + b);
                        }
                    break;
                  default:
                    names.push_back(field->name);
                    columns.emplace_back(field.get(), 0);
                }
          patches.resize(particles.size());
          for (unsigned int p = 0; p < particles.size(); ++p)
            {
              DataOutBase::Patch<0, dim> &patch = patches[p];
              patch.vertices[0]                 = particles.position[p];
              patch.patch_index                 = p;
              patch.data.reinit(columns.size(), 1);
              for (unsigned int c = 0; c < columns.size(); ++c)
                patch.data(c, 0) =
                  columns[c].first->component(p, columns[c].second);
            }
        }

      private:
        const std::vector<DataOutBase::Patch<0, dim>> &
        get_patches() const override
        {
          return patches;
        }

        std::vector<std::string>
        get_dataset_names() const override
        {
          return names;
        }

        std::vector<
          std::tuple<unsigned int,
                     unsigned int,
                     std::string,
                     DataComponentInterpretation::DataComponentInterpretation>>
        get_nonscalar_data_ranges() const override
        {
          return ranges;
        }

        std::vector<DataOutBase::Patch<0, dim>> patches;
        std::vector<std::string>                names;
        std::vector<
          std::tuple<unsigned int,
                     unsigned int,
                     std::string,
                     DataComponentInterpretation::DataComponentInterpretation>>
          ranges;
      };



      // Filter (join the duplicate vertices of a process), write, and
      // return the XDMF entry.
      template <int patch_dim, int dim>
      std::string
      write(const DataOutInterface<patch_dim, dim> &out,
            const std::string                      &filename,
            const std::string                      &name,
            const double                            time,
            const ReferenceCell                    &cell,
            const MPI_Comm                          communicator)
      {
        DataOutBase::DataOutFilter filter(
          DataOutBase::DataOutFilterFlags(true, true));
        out.write_filtered_data(filter);
        out.write_hdf5_parallel(filter, filename, communicator);
        return out.create_xdmf_entry(filter, name, time, communicator)
          .get_xdmf_content(3, cell);
      }
    } // namespace



    template <int dim>
    std::string
    write_particles(const std::string        &filename,
                    const std::string        &name,
                    const double              time,
                    const ParticleStore<dim> &particles,
                    const MPI_Comm            communicator)
    {
      const ParticlePatches<dim> patches(particles);
      return write(patches,
                   filename,
                   name,
                   time,
                   ReferenceCells::Vertex,
                   communicator);
    }



    template <int dim>
    std::string
    write_grid(const std::string                     &filename,
               const std::string                     &name,
               const double                           time,
               const BackgroundGrid<dim>             &grid,
               const std::vector<GridVtu::NodeArray> &arrays,
               const MPI_Comm                         communicator)
    {
      // deal.II's DataOut on the Q1 numbering: each process fills its
      // owned nodes, the ghost nodes come from their owners.
      using VectorType = LinearAlgebra::distributed::Vector<double>;
      const DoFHandler<dim> &dof_handler = grid.get_dof_handler();
      IndexSet               relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      std::vector<VectorType> columns(
        arrays.size(),
        VectorType(dof_handler.locally_owned_dofs(), relevant, communicator));
      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      for (unsigned int k = 0; k < arrays.size(); ++k)
        {
          for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
            columns[k][grid.global_node(i)] = arrays[k].values[i];
          columns[k].update_ghost_values();
          data_out.add_data_vector(columns[k], arrays[k].name);
        }
      data_out.build_patches();
      return write(data_out,
                   filename,
                   name,
                   time,
                   ReferenceCells::get_hypercube<dim>(),
                   communicator);
    }



    void
    write_xdmf(const std::string              &filename,
               const std::vector<std::string> &entries)
    {
      // The layout of deal.II's DataOutBase::write_xdmf_file(), from the
      // entries kept by the output series (through checkpoints too).
      std::ofstream out(filename);
      out << "<?xml version=\"1.0\" ?>\n"
             "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
             "<Xdmf Version=\"2.0\">\n"
             "  <Domain>\n"
             "    <Grid Name=\"CellTime\" GridType=\"Collection\" "
             "CollectionType=\"Temporal\">\n";
      for (const std::string &entry : entries)
        out << entry;
      out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    }



#define DCMPM_INSTANTIATE(dim)                                          \
  template std::string write_particles<dim>(const std::string &,        \
                                            const std::string &,        \
                                            const double,               \
                                            const ParticleStore<dim> &, \
                                            const MPI_Comm);            \
  template std::string write_grid<dim>(                                 \
    const std::string &,                                                \
    const std::string &,                                                \
    const double,                                                       \
    const BackgroundGrid<dim> &,                                        \
    const std::vector<GridVtu::NodeArray> &,                            \
    const MPI_Comm);
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace Hdf5Output
} // namespace dcmpm
