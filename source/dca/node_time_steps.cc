#include <dcmpm/dca/node_time_steps.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <cmath>

namespace dcmpm
{
  template <int dim>
  NodeTimeSteps<dim>::NodeTimeSteps(NodeFields<dim> &nodes)
    : stiffness_field(
        nodes.template declare_field<double>("stiffness_bound",
                                             NodeFieldFlags::particle_sum))
    , ratio_field(nodes.template declare_field<double>("time_step_ratio",
                                                       NodeFieldFlags::output,
                                                       "node_time_step_ratio"))
  {}



  template <int dim>
  void
  NodeTimeSteps<dim>::add_particle_stiffness(
    const BackgroundGrid<dim> &,
    const Transfer<dim>              &transfer,
    const ParticleStore<dim>         &particles,
    const std::vector<double>        &wave_speed,
    const std::vector<unsigned char> &constrained,
    NodeFields<dim>                  &nodes,
    const std::vector<unsigned int>  *subset) const
  {
    const unsigned int n_v = transfer.n_nodes_per_particle();
    Assert(n_v <= 64, ExcInternalError());
    double *const stiffness =
      nodes.template field<double>(stiffness_field).data();
    const bool axisymmetric = transfer.is_axisymmetric();
    const auto add_particle = [&](const unsigned int p) {
      const unsigned int   *cell_nodes = transfer.particle_nodes(p);
      const double         *N          = transfer.shape_values(p);
      const Tensor<1, dim> *dN         = transfer.shape_gradients(p);
      const double          c          = wave_speed[particles.body[p]];
      const double inverse_radius = axisymmetric ? 1 / transfer.radius(p) : 0;
      double       norm[64]; // n_v <= 4^3 (cubic B-splines in 3D)
      double       sum = 0;
      for (unsigned int v = 0; v < n_v; ++v)
        {
          const double hoop =
            (constrained[cell_nodes[v]] & 1) ? 0.0 : N[v] * inverse_radius;
          norm[v] = std::sqrt(dN[v].norm_square() + hoop * hoop);
          sum += norm[v];
        }
      const double weight = particles.mass[p] * c * c * sum;
      for (unsigned int v = 0; v < n_v; ++v)
        stiffness[cell_nodes[v]] += weight * norm[v];
    };
    if (axisymmetric)
      {
        if (subset != nullptr)
          for (const unsigned int p : *subset)
            add_particle(p);
        else
          for (unsigned int p = 0; p < particles.size(); ++p)
            add_particle(p);
        return;
      }
    // Planar runs: no hoop term, so neither the values nor the node
    // constraints are read; one loop body for the subset and all
    // particles, the arrays as plain pointers (see
    // Transfer::particles_to_grid(), which also does this fused into P2G).
    const unsigned int *const body = particles.body.data();
    const double *const       mass = particles.mass.data();
    const ParticleSelection   selected(subset, particles.size());
    for (unsigned int k = 0; k < selected.size(); ++k)
      {
        const unsigned int p = selected[k];
        const double       c = wave_speed[body[p]];
        add_planar_particle_stiffness<dim>(transfer.shape_gradients(p),
                                           transfer.particle_nodes(p),
                                           n_v,
                                           mass[p] * c * c,
                                           stiffness);
      }
  }



  template <int dim>
  double *
  NodeTimeSteps<dim>::stiffness_values(NodeFields<dim> &nodes) const
  {
    return nodes.template field<double>(stiffness_field).data();
  }



  template <int dim>
  const std::vector<double> &
  NodeTimeSteps<dim>::compute_ratios(const double     dt,
                                     NodeFields<dim> &nodes) const
  {
    const std::vector<double> &stiffness =
      nodes.template field<double>(stiffness_field);
    std::vector<double> &ratio = nodes.template field<double>(ratio_field);
    for (unsigned int i = 0; i < ratio.size(); ++i)
      ratio[i] = (nodes.mass[i] > 0 ?
                    0.5 * dt * std::sqrt(stiffness[i] / nodes.mass[i]) :
                    0.0);
    return ratio;
  }



  template class NodeTimeSteps<1>;
  template class NodeTimeSteps<2>;
  template class NodeTimeSteps<3>;
} // namespace dcmpm
