#include <dcmpm/grid/shape_functions.h>
#include <dcmpm/multiphase/volume_fractions.h>

namespace dcmpm
{
  namespace Multiphase
  {
    template <int dim>
    PhaseFractions
    phase_fractions(const BackgroundGrid<dim> &grid,
                    const DualMesh<dim>       &dual,
                    const ParticleStore<dim>  &particles,
                    const std::vector<bool>   &in_phase)
    {
      constexpr unsigned int n       = BackgroundGrid<dim>::nodes_per_cell;
      const unsigned int     n_nodes = grid.n_nodes();
      // Mass and volume per node, interleaved for one exchange.
      std::vector<double> sums(2 * n_nodes, 0.0);
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const unsigned int body = particles.body[p];
          if (body >= in_phase.size() || !in_phase[body])
            continue;
          const unsigned int c = particles.cell[p];
          // Only the values: they depend on the reference point alone.
          double values[n];
          Q1<dim>::evaluate_values(particles.reference_position[p], values);
          const auto &nodes = grid.cell_nodes(c);
          for (unsigned int v = 0; v < n; ++v)
            {
              sums[2 * nodes[v]] += particles.mass[p] * values[v];
              sums[2 * nodes[v] + 1] += particles.volume[p] * values[v];
            }
        }
      grid.sum_over_processes(sums.data(), 2);

      PhaseFractions result;
      result.volume_fraction.resize(n_nodes);
      result.density.resize(n_nodes);
      result.material_density.resize(n_nodes);
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          const double mass = sums[2 * i], volume = sums[2 * i + 1];
          result.volume_fraction[i]  = volume / dual.volume(i);
          result.density[i]          = mass / dual.volume(i);
          result.material_density[i] = (volume > 0 ? mass / volume : 0.0);
        }
      return result;
    }



    template PhaseFractions
    phase_fractions<1>(const BackgroundGrid<1> &,
                       const DualMesh<1> &,
                       const ParticleStore<1> &,
                       const std::vector<bool> &);
    template PhaseFractions
    phase_fractions<2>(const BackgroundGrid<2> &,
                       const DualMesh<2> &,
                       const ParticleStore<2> &,
                       const std::vector<bool> &);
    template PhaseFractions
    phase_fractions<3>(const BackgroundGrid<3> &,
                       const DualMesh<3> &,
                       const ParticleStore<3> &,
                       const std::vector<bool> &);
  } // namespace Multiphase
} // namespace dcmpm
