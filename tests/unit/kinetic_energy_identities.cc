// The kinetic-energy identities of the paper, every step, on a free 2D disk
// (no boundary, no body force):
//   consistent mass, eq. (26):
//     K^{n+1} - K^n = sum_i (u_i^n + du_i / 2) . sum_j m_ij du_j,
//   lumped mass, eq. (36):
//     K^{n+1} - K^n = sum_i (u_i^n + du_i / 2) . m_i du_i - D,
//     D = 1/4 sum_ij m_ij |du_i - du_j|^2 >= 0 (eq. 37),
// with du = u^L - u^n and m_ij = sum_p m_p S_i S_j (eq. 4), evaluated here
// from the particles of the start of the step with deal.II's FE_Q(1). Both
// hold to 1e-10 relative to K^n; for lumped mass the D that
// dcmpm writes to its history equals the D of eq. (37). The consistent case
// runs without the small-node remedy (the remedy changes m_ij; then the
// identity holds with the remedied matrix and a D of its own). The body is a
// box whose edges cut cells, so there are small nodes, but no cell holds a
// single particle, so the particle-built matrix is regular (a disk's edge
// has cells with one particle, whose nodes then have proportional rows: the
// singular case that needs the remedy).

#include <dcmpm/simulator/simulator.h>

#include <deal.II/fe/fe_q.h>

#include <iostream>
#include <map>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const FE_Q<2> fe(1);

  for (const std::string mass : {"lumped", "consistent"})
    for (const std::string dca : {"distribution coefficients", "none"})
      {
        Simulator<2> simulator(Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set End time = 1
  set Time step mode = cfl
  set CFL number = 0.05
  set Maximum number of steps = 25
end
subsection Mesh
  set Subdivisions = 16
end
subsection Algorithm
  set Mass matrix = )" + mass + R"(
  set Small mass algorithm = )" + dca + R"(
  # the paper's test, which finds the disk's light edge nodes at this step
  set Small mass threshold = 0.04
end
subsection Stability monitor
  # the plain consistent matrix without the DCA grows unstable within these
  # steps (see doc/mass_matrix.md); the identities hold all the same
  set Energy growth tolerance = 1e30
end
subsection Consistent mass
  set CG tolerance = 1e-13
  set Small mass remedy = none
end
subsection Body 0
  set Region = box
  set Box lower corner = 0.3, 0.27
  set Box upper corner = 0.71, 0.66
  set Density = 1000
  set Initial velocity = 0.1 - 2 * (y - 0.494) + 0.3 * x * x; 0.05 + 2 * (x - 0.513)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
)"));
        const auto  &particles      = simulator.get_particles();
        const auto  &grid           = simulator.get_grid();
        const auto  &nodes          = simulator.get_nodes();
        double       worst_identity = 0, worst_d = 0, smallest_d = 1e300;
        unsigned int small_nodes = 0;
        while (!simulator.finished())
          {
            // the particles at the start of the step
            const auto   cells     = particles.cell;
            const auto   reference = particles.reference_position;
            const auto   masses    = particles.mass;
            const double k0        = simulator.get_energies().kinetic;
            simulator.advance();
            const double dk = simulator.get_energies().kinetic - k0;
            small_nodes =
              std::max(small_nodes,
                       simulator.get_coefficients().n_small_nodes());

            // sum_i (u_i + du_i/2) . (M du)_i and D from the particles
            double u_m_du = 0, du_m_du = 0, d = 0;
            for (unsigned int p = 0; p < cells.size(); ++p)
              {
                const auto  &n = grid.cell_nodes(cells[p]);
                Tensor<1, 2> u_p, du_p;
                double       S[4];
                for (unsigned int a = 0; a < 4; ++a)
                  {
                    S[a] = fe.shape_value(a, reference[p]);
                    u_p += S[a] * nodes.velocity[n[a]];
                    du_p += S[a] * (nodes.lagrangian_velocity[n[a]] -
                                    nodes.velocity[n[a]]);
                  }
                u_m_du += masses[p] * u_p * du_p;
                du_m_du += masses[p] * du_p * du_p;
                for (unsigned int a = 0; a < 4; ++a)
                  for (unsigned int b = 0; b < 4; ++b)
                    {
                      const Tensor<1, 2> jump =
                        (nodes.lagrangian_velocity[n[a]] -
                         nodes.velocity[n[a]]) -
                        (nodes.lagrangian_velocity[n[b]] -
                         nodes.velocity[n[b]]);
                      d += 0.25 * masses[p] * S[a] * S[b] * jump.norm_square();
                    }
              }
            double rhs;
            if (mass == "consistent")
              rhs = u_m_du + 0.5 * du_m_du;
            else
              {
                rhs = -d;
                for (unsigned int i = 0; i < grid.n_nodes(); ++i)
                  {
                    const Tensor<1, 2> du =
                      nodes.lagrangian_velocity[i] - nodes.velocity[i];
                    rhs += nodes.mass[i] * (nodes.velocity[i] + 0.5 * du) * du;
                  }
                worst_d =
                  std::max(worst_d,
                           std::abs(simulator.get_step_record().dissipation -
                                    d) /
                             std::max(d, 1e-300));
                smallest_d = std::min(smallest_d, d);
              }
            worst_identity = std::max(worst_identity, std::abs(dk - rhs) / k0);
          }
        std::cout << mass << ", " << dca << ": identity " << worst_identity
                  << " D " << worst_d << " smallest D " << smallest_d
                  << std::endl;
        deallog << mass << " mass, small mass algorithm " << dca << ": "
                << simulator.get_step()
                << " steps, small nodes present: " << yes_no(small_nodes > 0)
                << std::endl;
        deallog << "  kinetic-energy identity (eq. "
                << (mass == "consistent" ? "26" : "36")
                << ") to 1e-10: " << yes_no(worst_identity < 1e-10)
                << std::endl;
        if (mass == "lumped")
          deallog << "  history D equals eq. (37) to 1e-10: "
                  << yes_no(worst_d < 1e-10)
                  << "; D >= 0: " << yes_no(smallest_d >= 0) << std::endl;
      }
}
