// The consistent mass matrix on a configuration small enough to do by hand.
// Mesh [0, 2] with nodes at x = 0, 1, 2; particles (mass) at 0.25 (1),
// 0.5 (2) and 1.9 (0.5), so S = (0.75, 0.25), (0.5, 0.5) and, in the second
// cell, (0.1, 0.9). By eq. (4):
//   m_00 = 0.5625 + 0.5 = 1.0625, m_01 = 0.1875 + 0.5 = 0.6875,
//   m_11 = 0.0625 + 0.5 + 0.005 = 0.5675, m_12 = 0.045, m_22 = 0.405,
// with row sums 1.75, 1.3, 0.45: the lumped masses of eq. (7).
// With a remedy threshold of 0.4 node 2 is lumped (0.45 < 0.4 * 1.3, while
// node 1 has 1.3 > 0.4 * 1.75); the remedy moves
// m_12 to the diagonals: m_11 = 0.6125, m_22 = 0.45, m_12 = 0; the row sums
// stay 1.75, 1.3, 0.45 and the matrix stays symmetric.
// In 2D, on random particles of a distorted mesh, the assembled matrix is
// compared entry by entry with sum_p m_p S_i S_j computed here from deal.II's
// FE_Q<2>(1), and with that matrix remedied here; both are symmetric with
// row sums equal to the lumped masses.

#include <dcmpm/simulator/simulator.h>

#include <deal.II/fe/fe_q.h>

#include <fstream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  const std::string one_d = R"(
set Dimension = 1
subsection Simulation
  set End time = 1
  set Time step = 1e-6
end
subsection Mesh
  set Box lower corner = 0
  set Box upper corner = 2
  set Subdivisions = 2
end
subsection Algorithm
  set Mass matrix = consistent
  set Small mass threshold = 0.04
end
subsection Body 0
  set Region = file
  set Particle file = three_particles.txt
  set Density = 1
end
)";
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  {
    std::ofstream file("three_particles.txt");
    file << "0.25 1\n0.5 2\n1.9 0.5\n";
  }
  for (const std::string remedy : {"none", "lump small nodes"})
    {
      Simulator<1> simulator(Parameters::read_string(
        one_d + "subsection Consistent mass\n  set Small mass remedy = " +
        remedy + "\n  set Remedy threshold = 0.4\nend\n"));
      simulator.advance();
      const auto               &grid = simulator.get_grid();
      std::vector<unsigned int> node(3);
      for (unsigned int i = 0; i < 3; ++i)
        node[static_cast<unsigned int>(grid.node_position(i)[0] + 0.5)] = i;
      deallog << "Small mass remedy = " << remedy << std::endl;
      for (unsigned int a = 0; a < 3; ++a)
        {
          double sum = 0;
          deallog << "  row " << a << ":";
          for (unsigned int b = 0; b < 3; ++b)
            {
              const double m =
                simulator.get_mass_matrix().entry(node[a],
                                                  node[b],
                                                  simulator.get_nodes());
              sum += m;
              deallog << ' ' << m;
            }
          deallog << "  sum " << sum << ", lumped mass "
                  << simulator.get_nodes().mass[node[a]] << std::endl;
        }
    }

  for (const std::string remedy : {"none", "lump small nodes"})
    {
      Simulator<2> simulator(Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set End time = 1
  set Time step = 1e-4
end
subsection Mesh
  set Subdivisions = 6
  set Random distortion = 0.25
end
subsection Algorithm
  set Mass matrix = consistent
  set Small mass threshold = 0.04
end
subsection Consistent mass
  set Small mass remedy = )" + remedy + R"(
end
subsection Body 0
  set Region = sphere
  set Center = 0.52, 0.47
  set Radius = 0.3
  set Particles per cell per direction = 2
end
)"));
      const auto  &particles = simulator.get_particles();
      const auto  &grid      = simulator.get_grid();
      // sum_p m_p S_i S_j with deal.II's element, at the positions of the
      // start of the step
      FullMatrix<double> expected(grid.n_nodes(), grid.n_nodes());
      const FE_Q<2>      fe(1);
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const auto &nodes = grid.cell_nodes(particles.cell[p]);
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int b = 0; b < 4; ++b)
              expected(nodes[a], nodes[b]) +=
                particles.mass[p] *
                fe.shape_value(a, particles.reference_position[p]) *
                fe.shape_value(b, particles.reference_position[p]);
        }
      simulator.advance();
      const auto &mass_matrix  = simulator.get_mass_matrix();
      const auto &node_fields  = simulator.get_nodes();
      const auto &coefficients = simulator.get_coefficients();
      // The remedy by hand: entries coupling a node with mass ratio below
      // the default remedy threshold 0.3 move to the diagonal of their row.
      if (remedy != "none")
        for (unsigned int i = 0; i < grid.n_nodes(); ++i)
          for (unsigned int j = 0; j < grid.n_nodes(); ++j)
            if (i != j && (coefficients.mass_ratio(i) < 0.3 ||
                           coefficients.mass_ratio(j) < 0.3))
              {
                expected(i, i) += expected(i, j);
                expected(i, j) = 0;
              }
      double difference = 0, asymmetry = 0, row_sum_error = 0, largest = 0;
      unsigned int small_couplings = 0;
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          if (!(node_fields.mass[i] > 0))
            continue;
          double sum = 0;
          for (unsigned int j = 0; j < grid.n_nodes(); ++j)
            {
              const double m = mass_matrix.entry(i, j, node_fields);
              sum += m;
              largest = std::max(largest, std::abs(m));
              asymmetry =
                std::max(asymmetry,
                         std::abs(m - mass_matrix.entry(j, i, node_fields)));
              if (i != j && m != 0 &&
                  (coefficients.mass_ratio(i) < 0.3 ||
                   coefficients.mass_ratio(j) < 0.3))
                ++small_couplings;
              difference = std::max(difference, std::abs(m - expected(i, j)));
            }
          row_sum_error =
            std::max(row_sum_error, std::abs(sum - node_fields.mass[i]));
        }
      deallog << "2D, Small mass remedy = " << remedy
              << ": small nodes present: "
              << yes_no(coefficients.n_small_nodes() > 0) << std::endl;
      deallog << "  equals sum_p m_p S_i S_j (remedied by hand) to 1e-14 "
                 "relative: "
              << yes_no(difference < 1e-14 * largest) << std::endl;
      deallog << "  symmetric to 1e-14 relative: "
              << yes_no(asymmetry < 1e-14 * largest) << std::endl;
      deallog << "  row sums equal the lumped masses to 1e-14 relative: "
              << yes_no(row_sum_error < 1e-14 * largest) << std::endl;
      deallog
        << "  off-diagonal entries of nodes below the remedy threshold left: "
        << (small_couplings == 0 ? "none" : "some") << std::endl;
    }
}
