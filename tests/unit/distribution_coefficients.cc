// The distribution coefficients on hand-made node masses.
//
// 1D, nodes at x = 0..4 with masses 1, 4, 0.01, 0, 0 and alpha = 0.04:
//  - node 2 is small (0.01 < 0.04 * 4); over {1, 2, 3} the square roots of
//    the masses are 2, 0.1, 0, so C_21 = 2/2.1, C_22 = 0.1/2.1, C_23 = 0;
//  - node 3 is massless next to node 2: not counted as small, but its row
//    C_32 = 1 moves any force it has;
//  - nodes 0 and 1 keep C_li = delta_li; node 4 is outside the material.
// Forces f = 1, 2, 3, 4, 5 become sum_l C_li f_l:
//   f_0 = 1, f_1 = 2 + 3 * 2/2.1 = 4.857142857, f_2 = 3 * 0.1/2.1 + 4 =
//   4.142857143, f_3 = 0, f_4 = 5 (sum 15 as before).
// 2D, random masses with some tiny ones: every row sums to one, rows above
// the threshold are delta, and C_li is non-zero only for i in {l} U N(l).

#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/grid/background_grid.h>

#include <random>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  {
    MeshParameters mesh;
    mesh.lower_corner = {0};
    mesh.upper_corner = {4};
    mesh.subdivisions = {4};
    const BackgroundGrid<1> grid(mesh, ".", MPI_COMM_WORLD);

    // node index of the node at x = k
    std::vector<unsigned int> node(5);
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      node[static_cast<unsigned int>(grid.node_position(i)[0] + 0.5)] = i;
    const double        by_x[5] = {1, 4, 0.01, 0, 0};
    std::vector<double> mass(5);
    for (unsigned int k = 0; k < 5; ++k)
      mass[node[k]] = by_x[k];

    DistributionCoefficients c;
    c.compute(mass,
              std::vector<char>(mass.size(), 1),
              grid.adjacency_offsets,
              grid.adjacency_indices,
              0.04,
              true);
    deallog << "1D: number of small nodes " << c.n_small_nodes() << std::endl;
    for (unsigned int l = 0; l < 5; ++l)
      {
        deallog << "row " << l << " (small: " << yes_no(c.is_small(node[l]))
                << "):";
        double sum = 0;
        for (unsigned int i = 0; i < 5; ++i)
          {
            deallog << ' ' << c.coefficient(node[l], node[i]);
            sum += c.coefficient(node[l], node[i]);
          }
        deallog << "  sum " << sum << std::endl;
      }
    deallog << "C_21 - 2/2.1 = " << c.coefficient(node[2], node[1]) - 2 / 2.1
            << ", C_22 - 0.1/2.1 = "
            << c.coefficient(node[2], node[2]) - 0.1 / 2.1 << std::endl;

    std::vector<Tensor<1, 1>> force(5);
    for (unsigned int k = 0; k < 5; ++k)
      force[node[k]][0] = k + 1;
    c.distribute_forces(force);
    deallog << "distributed forces:";
    double total = 0;
    for (unsigned int k = 0; k < 5; ++k)
      {
        deallog << ' ' << force[node[k]][0];
        total += force[node[k]][0];
      }
    deallog << "  total " << total << std::endl;

    // u_hat_l = sum_i C_li u_i: for u = x, u_hat_2 = (2 * 1 + 0.1 * 2) / 2.1
    std::vector<Tensor<1, 1>> u(5), u_hat;
    for (unsigned int k = 0; k < 5; ++k)
      u[node[k]][0] = k;
    c.weight_velocities(u, u_hat);
    deallog << "weighted velocity at node 2 minus 2.2/2.1: "
            << u_hat[node[2]][0] - 2.2 / 2.1 << std::endl;

    DistributionCoefficients off;
    off.compute(mass,
                std::vector<char>(mass.size(), 1),
                grid.adjacency_offsets,
                grid.adjacency_indices,
                0.04,
                false);
    deallog << "DCA off: small nodes counted " << off.n_small_nodes()
            << ", C_21 = " << off.coefficient(node[2], node[1])
            << ", C_22 = " << off.coefficient(node[2], node[2]) << std::endl;
  }

  {
    MeshParameters mesh;
    mesh.lower_corner = {0, 0};
    mesh.upper_corner = {1, 1};
    mesh.subdivisions = {6, 5};
    const BackgroundGrid<2> grid(mesh, ".", MPI_COMM_WORLD);
    std::mt19937            random(42);
    std::vector<double>     mass(grid.n_nodes());
    for (double &m : mass)
      {
        const double r = std::uniform_real_distribution<>(0, 1)(random);
        m              = (r < 0.3 ? 1e-4 * r : r);
      }
    DistributionCoefficients c;
    c.compute(mass,
              std::vector<char>(mass.size(), 1),
              grid.adjacency_offsets,
              grid.adjacency_indices,
              0.04,
              true);
    unsigned int bad_sums = 0, bad_delta = 0, outside_support = 0;
    for (unsigned int l = 0; l < grid.n_nodes(); ++l)
      {
        double sum = 0;
        for (unsigned int i = 0; i < grid.n_nodes(); ++i)
          {
            const double value = c.coefficient(l, i);
            sum += value;
            const bool neighbour =
              std::find(grid.adjacency_indices.begin() +
                          grid.adjacency_offsets[l],
                        grid.adjacency_indices.begin() +
                          grid.adjacency_offsets[l + 1],
                        i) !=
              grid.adjacency_indices.begin() + grid.adjacency_offsets[l + 1];
            if (value != 0 && !neighbour)
              ++outside_support;
            if (!c.is_small(l) && value != (i == l ? 1.0 : 0.0))
              ++bad_delta;
          }
        if (std::abs(sum - 1) > 1e-14)
          ++bad_sums;
      }
    deallog << "2D: some nodes are small: " << yes_no(c.n_small_nodes() > 0)
            << std::endl;
    deallog << "rows not summing to one: " << bad_sums << std::endl;
    deallog << "rows above the threshold that are not delta: " << bad_delta
            << std::endl;
    deallog << "coefficients outside {l} U N(l): " << outside_support
            << std::endl;
  }
}
