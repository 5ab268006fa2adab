#include <dcmpm/background_grid.h>
#include <dcmpm/particle_store.h>
#include <dcmpm/transfer.h>

namespace dcmpm
{
  template <int dim>
  Transfer<dim>::Transfer(const bool axisymmetric)
    : axisymmetric(axisymmetric)
  {
    Assert(!axisymmetric || dim == 2, ExcNotImplemented());
  }



  template <int dim>
  void
  Transfer<dim>::evaluate_shape_functions(const BackgroundGrid<dim> &grid,
                                          const ParticleStore<dim>  &particles)
  {
    const unsigned int n = particles.size();
    values.resize(n * nodes_per_cell);
    gradients.resize(n * nodes_per_cell);
    for (unsigned int p = 0; p < n; ++p)
      grid.shape_values_and_gradients(particles.cell[p],
                                      particles.reference_position[p],
                                      &values[p * nodes_per_cell],
                                      &gradients[p * nodes_per_cell]);
    if (axisymmetric)
      {
        radius_.resize(n);
        for (unsigned int p = 0; p < n; ++p)
          radius_[p] = particles.position[p][0];
      }
  }



  template <int dim>
  void
  Transfer<dim>::particles_to_grid(
    const BackgroundGrid<dim>       &grid,
    const ParticleStore<dim>        &particles,
    NodeFields<dim>                 &nodes,
    const std::vector<unsigned int> *subset) const
  {
    // Plain pointers: the store to the char array 'touched' may alias
    // anything, and would otherwise make the compiler reload every array's
    // address after it.
    double *const         mass           = nodes.mass.data();
    char *const           touched        = nodes.touched.data();
    Tensor<1, dim> *const momentum_sum   = nodes.momentum.data();
    Tensor<1, dim> *const internal_force = nodes.internal_force.data();
    const auto            add_particle   = [&](const unsigned int p) {
      const auto           &cell_nodes = grid.cell_nodes(particles.cell[p]);
      const double         *N          = &values[p * nodes_per_cell];
      const Tensor<1, dim> *dN = &gradients[p * nodes_per_cell];
      const double          m  = particles.mass[p];
      const Tensor<1, dim>  momentum = m * particles.velocity[p];
      // -v_p sigma_p, so that the force is (v sigma) applied to grad S.
      const Tensor<2, dim> vs =
        -particles.volume[p] * Tensor<2, dim>(particles.stress[p]);
      // Axisymmetric runs: the hoop stress pulls the material towards the
      // axis, f_i,r -= v_p sigma_thetatheta S_i(x_p) / r_p.
      const double hoop_force =
        axisymmetric ?
                       -particles.volume[p] * particles.hoop_stress[p] / radius_[p] :
                       0.0;
      for (unsigned int v = 0; v < nodes_per_cell; ++v)
        {
          const unsigned int i = cell_nodes[v];
          mass[i] += m * N[v];
          touched[i] = 1;
          momentum_sum[i] += N[v] * momentum;
          internal_force[i] += vs * dN[v];
          if (axisymmetric)
            internal_force[i][0] += hoop_force * N[v];
        }
    };
    if (subset != nullptr)
      for (const unsigned int p : *subset)
        add_particle(p);
    else
      {
        const unsigned int n_particles = particles.size();
        for (unsigned int p = 0; p < n_particles; ++p)
          add_particle(p);
      }
  }



  template <int dim>
  typename Transfer<dim>::KineticSums
  Transfer<dim>::grid_to_particles(
    const BackgroundGrid<dim>         &grid,
    const NodeFields<dim>             &nodes,
    const double                       dt,
    ParticleStore<dim>                &particles,
    const std::vector<unsigned int>   *subset,
    const std::vector<Tensor<1, dim>> *position_velocity) const
  {
    KineticSums                        sums;
    const std::vector<Tensor<1, dim>> &u_position =
      position_velocity != nullptr ? *position_velocity : nodes.velocity;
    const auto move_particle = [&](const unsigned int p) {
      const auto    &cell_nodes = grid.cell_nodes(particles.cell[p]);
      const double  *N          = &values[p * nodes_per_cell];
      Tensor<1, dim> du, u_mean;
      for (unsigned int v = 0; v < nodes_per_cell; ++v)
        {
          const unsigned int    i  = cell_nodes[v];
          const Tensor<1, dim> &uL = nodes.lagrangian_velocity[i];
          du += N[v] * (uL - nodes.velocity[i]);
          u_mean += N[v] * (uL + u_position[i]);
        }
      sums.change_squared += particles.mass[p] * du.norm_square();
      sums.old_times_new += particles.mass[p] * (particles.velocity[p] *
                                                 (particles.velocity[p] + du));
      particles.velocity[p] += du;
      particles.position[p] += (0.5 * dt) * u_mean;
    };
    if (subset != nullptr)
      for (const unsigned int p : *subset)
        move_particle(p);
    else
      for (unsigned int p = 0; p < particles.size(); ++p)
        move_particle(p);
    return sums;
  }



  template class Transfer<1>;
  template class Transfer<2>;
  template class Transfer<3>;
} // namespace dcmpm
