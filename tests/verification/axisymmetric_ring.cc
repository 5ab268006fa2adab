// The axisymmetric (r, z) formulation against closed-form values, on a
// thick-walled tube r in [1, 2], z in [0.5, 1.5] (2 x 2 particles per cell
// of a 12 x 8 mesh on [0, 3] x [0, 2]):
//  - ring volumes: the particle volumes sum to pi (r2^2 - r1^2) H = 3 pi
//    exactly (2 pi r is linear, and the two particle columns per cell
//    integrate linear functions exactly), the masses to density times that;
//  - hoop force: a uniform stress sigma_rr = sigma_thetatheta = s (and
//    sigma_zz = sigma_rz = 0) is in equilibrium, d sigma_rr / dr +
//    (sigma_rr - sigma_thetatheta) / r = 0, so the internal force of every
//    node inside the tube vanishes - but only with the hoop term
//    -v_p sigma_thetatheta S_i / r_p, which the test also switches off to
//    show that the radial forces are then of order s times the volume;
//  - stress update: the node velocities u = (e r, 0) (uniform radial
//    stretching) give at every particle L = diag(e, 0), the hoop rate
//    u_r / r = e, and after one step sigma_rr = sigma_thetatheta =
//    dt e (2 lambda + 2 mu), sigma_zz = 2 dt e lambda, sigma_rz = 0, and the
//    volume ratio (1 + dt e)^2.

#include <dcmpm/base/parameters.h>
#include <dcmpm/bodies/bodies.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/material/linear_elastic.h>
#include <dcmpm/material/stress_update.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <deal.II/base/numbers.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Parameters  parameters = Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set Geometry = axisymmetric
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 3, 2
  set Subdivisions = 12, 8
end
subsection Boundary conditions
  set Velocity conditions = 0: axis
end
subsection Body 0
  set Region = box
  set Box lower corner = 1, 0.5
  set Box upper corner = 2, 1.5
  set Density = 2
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.25
  end
end
)");
  BackgroundGrid<2> grid(parameters.mesh, ".", MPI_COMM_WORLD);
  ParticleStore<2>  particles;
  create_particles(parameters, grid, particles);
  const std::vector<std::unique_ptr<Material::Interface<2>>> materials =
    Material::create_models<2>(parameters);
  const auto &elastic =
    dynamic_cast<const Material::LinearElastic<2> &>(*materials[0]);

  // Ring volumes and masses.
  double volume = 0, mass = 0;
  for (unsigned int p = 0; p < particles.size(); ++p)
    {
      volume += particles.volume[p];
      mass += particles.mass[p];
    }
  const double exact_volume = 3 * numbers::PI;
  std::cout << "volume " << volume << " mass " << mass << std::endl;
  deallog << "particle volumes sum to 3 pi (1e-12): "
          << yes_no(std::abs(volume / exact_volume - 1) < 1e-12) << std::endl;
  deallog << "particle masses sum to 6 pi (1e-12): "
          << yes_no(std::abs(mass / (2 * exact_volume) - 1) < 1e-12)
          << std::endl;

  // Uniform stress in equilibrium: zero force at nodes inside the tube.
  const double s = 3.0;
  for (unsigned int p = 0; p < particles.size(); ++p)
    {
      particles.stress[p]       = 0;
      particles.stress[p][0][0] = s;
      particles.hoop_stress[p]  = s;
    }
  for (const bool axisymmetric : {true, false})
    {
      Transfer<2> transfer(axisymmetric);
      transfer.evaluate_shape_functions(grid, particles);
      NodeFields<2> nodes;
      nodes.reinit(grid.n_nodes());
      transfer.particles_to_grid(grid, particles, nodes);
      double largest_inside = 0;
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          const Point<2> &x = grid.node_position(i);
          if (x[0] > 1 + 1e-9 && x[0] < 2 - 1e-9 && x[1] > 0.5 + 1e-9 &&
              x[1] < 1.5 - 1e-9)
            largest_inside =
              std::max(largest_inside, nodes.internal_force[i].norm());
        }
      // Scale: s times the volume of one cell's ring at r = 1.5.
      const double scale = s * 2 * numbers::PI * 1.5 * 0.25 * 0.25;
      std::cout << (axisymmetric ? "with" : "without")
                << " hoop term: largest interior force / scale "
                << largest_inside / scale << std::endl;
      if (axisymmetric)
        deallog << "with the hoop term the interior node forces vanish "
                   "(1e-12 of s v_cell): "
                << yes_no(largest_inside < 1e-12 * scale) << std::endl;
      else
        deallog << "without it they are of order s v_cell (> 0.1): "
                << yes_no(largest_inside > 0.1 * scale) << std::endl;
    }

  // Uniform radial stretching: exact stress and volume after one step.
  for (unsigned int p = 0; p < particles.size(); ++p)
    {
      particles.stress[p]      = 0;
      particles.hoop_stress[p] = 0;
    }
  const double rate = 1e-3, dt = 0.01;
  Transfer<2>  transfer(true);
  transfer.evaluate_shape_functions(grid, particles);
  NodeFields<2> nodes;
  nodes.reinit(grid.n_nodes());
  for (unsigned int i = 0; i < grid.n_nodes(); ++i)
    nodes.weighted_velocity[i][0] = rate * grid.node_position(i)[0];
  const std::vector<double> old_volume = particles.volume;
  elastic.update_stresses({grid, transfer, nodes, dt, true, true},
                          0,
                          particles);
  const double lambda = elastic.lambda(), mu = elastic.shear_modulus();
  const double expected_radial = dt * rate * (2 * lambda + 2 * mu);
  const double expected_axial  = dt * rate * 2 * lambda;
  double       stress_error = 0, volume_error = 0;
  for (unsigned int p = 0; p < particles.size(); ++p)
    {
      stress_error =
        std::max({stress_error,
                  std::abs(particles.stress[p][0][0] - expected_radial),
                  std::abs(particles.hoop_stress[p] - expected_radial),
                  std::abs(particles.stress[p][1][1] - expected_axial),
                  std::abs(particles.stress[p][0][1])});
      volume_error = std::max(volume_error,
                              std::abs(particles.volume[p] / old_volume[p] -
                                       (1 + dt * rate) * (1 + dt * rate)));
    }
  std::cout << "stress error " << stress_error / expected_radial
            << " volume ratio error " << volume_error << std::endl;
  deallog << "sigma_rr = sigma_thetatheta = dt e (2 lambda + 2 mu), "
             "sigma_zz = 2 dt e lambda, sigma_rz = 0 (1e-12): "
          << yes_no(stress_error < 1e-12 * expected_radial) << std::endl;
  deallog << "volume ratio (1 + dt e)^2 (1e-14): "
          << yes_no(volume_error < 1e-14) << std::endl;
}
