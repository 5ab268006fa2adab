#include <dcmpm/output/particle_vtu.h>
#include <dcmpm/particles/particle_store.h>

#include <cstdint>

#include "vtu_format.h"

namespace dcmpm
{
  namespace ParticleVtu
  {
    using VtuFormat::write_array;

    namespace
    {
      // How a field appears in the file: its VTK type and how many
      // components it is padded to.
      struct Layout
      {
        const ParticleFieldBase *field;
        bool                     integer;
        unsigned int             n_components;
      };

      template <int dim>
      std::vector<Layout>
      layout(const ParticleStore<dim> &particles)
      {
        std::vector<Layout> arrays;
        for (const auto &field : particles.field_list())
          if (field->flags & FieldFlags::vtu)
            {
              unsigned int n = 1;
              if (field->kind == FieldKind::vector)
                n = 3;
              else if (field->kind == FieldKind::tensor ||
                       field->kind == FieldKind::symmetric_tensor)
                n = 9;
              arrays.push_back(
                {field.get(), field->kind == FieldKind::index, n});
            }
        return arrays;
      }

      // The component of the padded array: vectors (x, y, z), tensors
      // row by row in 3x3.
      double
      padded(const ParticleFieldBase &field,
             const unsigned int       p,
             const unsigned int       c,
             const unsigned int       n_padded,
             const unsigned int       dim)
      {
        if (n_padded == 1)
          return field.component(p, 0);
        if (n_padded == 3)
          return c < dim ? field.component(p, c) : 0.0;
        const unsigned int i = c / 3, j = c % 3;
        return (i < dim && j < dim) ? field.component(p, i * dim + j) : 0.0;
      }
    } // namespace



    template <int dim>
    void
    write(std::ostream &out, const ParticleStore<dim> &particles)
    {
      const std::size_t n = particles.size();
      VtuFormat::write_header(out, "UnstructuredGrid");
      out << "  <UnstructuredGrid>\n"
          << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n
          << "\">\n      <Points>\n";
      std::vector<double> points(3 * n, 0.0);
      for (std::size_t p = 0; p < n; ++p)
        for (unsigned int d = 0; d < dim; ++d)
          points[3 * p + d] = particles.position[p][d];
      write_array(out, "Float64", "", 3, points);
      out << "      </Points>\n      <Cells>\n";
      std::vector<std::int64_t> connectivity(n), offsets(n);
      for (std::size_t p = 0; p < n; ++p)
        {
          connectivity[p] = p;
          offsets[p]      = p + 1;
        }
      write_array(out, "Int64", "connectivity", 1, connectivity);
      write_array(out, "Int64", "offsets", 1, offsets);
      // VTK_VERTEX = 1
      write_array(out, "UInt8", "types", 1, std::vector<std::uint8_t>(n, 1));
      out << "      </Cells>\n      <PointData>\n";
      for (const Layout &array : layout(particles))
        {
          const unsigned int m = array.n_components;
          if (array.integer)
            {
              std::vector<std::int64_t> values(n);
              for (std::size_t p = 0; p < n; ++p)
                values[p] =
                  static_cast<std::int64_t>(array.field->component(p, 0));
              write_array(out, "Int64", array.field->name, 1, values);
            }
          else
            {
              std::vector<double> values(m * n);
              for (std::size_t p = 0; p < n; ++p)
                for (unsigned int c = 0; c < m; ++c)
                  values[m * p + c] = padded(*array.field, p, c, m, dim);
              write_array(out, "Float64", array.field->name, m, values);
            }
        }
      out << "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n"
             "</VTKFile>\n";
    }



    template <int dim>
    void
    write_record(std::ostream                   &out,
                 const std::vector<std::string> &pieces,
                 const ParticleStore<dim>       &particles)
    {
      VtuFormat::write_header(out, "PUnstructuredGrid");
      out << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
             "    <PPoints>\n"
             "      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
             "    </PPoints>\n"
             "    <PPointData>\n";
      for (const Layout &array : layout(particles))
        VtuFormat::write_record_array(out,
                                      array.integer ? "Int64" : "Float64",
                                      array.field->name,
                                      array.n_components);
      out << "    </PPointData>\n";
      for (const std::string &piece : pieces)
        out << "    <Piece Source=\"" << piece << "\"/>\n";
      out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    }



    template void
    write<1>(std::ostream &, const ParticleStore<1> &);
    template void
    write<2>(std::ostream &, const ParticleStore<2> &);
    template void
    write<3>(std::ostream &, const ParticleStore<3> &);
    template void
    write_record<1>(std::ostream &,
                    const std::vector<std::string> &,
                    const ParticleStore<1> &);
    template void
    write_record<2>(std::ostream &,
                    const std::vector<std::string> &,
                    const ParticleStore<2> &);
    template void
    write_record<3>(std::ostream &,
                    const std::vector<std::string> &,
                    const ParticleStore<3> &);
  } // namespace ParticleVtu
} // namespace dcmpm
