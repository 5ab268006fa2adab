// The gas phase alone (`Number of bodies = 0`), its initial state given as
// functions of position, against the exact solution of the Riemann problem
// of the equations it solves: the coupled gas has no energy equation, it
// stays on one isentrope p = K rho^gamma, so its Riemann problem is that of
// the isentropic Euler equations (the "p-system"; e.g. Toro, "Riemann
// Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., 2009,
// section 2.4 / Smoller, "Shock Waves and Reaction-Diffusion Equations",
// chapter 17): a rarefaction keeps the Riemann invariant u +- 2c/(gamma-1),
// a shock satisfies the jump conditions of mass and momentum alone,
// u* = u_K -+ sqrt((p* - p_K)(rho* - rho_K) / (rho* rho_K)).
//  1. Sod's densities on one isentrope (gamma = 1.4, K = 1): rho = 1 for
//     x < 0.5 and 0.125 beyond, p = rho^1.4, at rest, walls, t = 0.15 (the
//     rarefaction's head reaches x = 0.32, the shock x = 0.77: the walls
//     see nothing). Density = 'x < 0.5 ? 1 : 0.125' and Pressure =
//     '(x < 0.5 ? 1 : 0.125)^1.4'.
//     - L1 errors of density and velocity on 100 and 200 cells: the
//       scheme is first order (donor cell), so the error on 200 cells is
//       1/2^(1/2) to 1/2 of the one on 100 (a shock converges with h, the
//       rarefaction's corners with about h^(1/2)..h): the ratio between 1.3
//       and 2.2; a coarse bound on the density error on 100 cells (0.02:
//       a wrong star state or shock speed misses it several times over,
//       the star density and the shock position are each checked below);
//     - the plateau between the rarefaction's tail and the shock has the
//       exact star density within 1 % (200 cells), and the shock (the
//       density's steepest drop) lies within two cells of the exact one;
//     - mass exact (1e-13) and momentum (p_L - p_R) t, the walls' pressure
//       (1e-10).
//  2. Two streams colliding, u = 1 for x < 0.5, -1 beyond (0 at the
//     middle node: symmetric data) at a uniform rho = 1, p = 1 (a function
//     for the velocity only), t = 0.1: two shocks leaving the middle at
//     rest, each within two cells of its exact position; between them
//     (0.03 away from the shocks) the mean density is the exact star
//     density (1 %) and the middle node is at rest (round-off). The nodes
//     there alternate about the mean by up to 15 % (printed, not checked:
//     an odd-even mode that the coupled step's centred pressure gradient
//     does not damp where the compression is strong, doc/multiphase.md).
//  3. Problem 1 along y on a 2 x 100 mesh (functions of y): every column
//     of nodes equals the 1D solution (1e-12).

#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  constexpr double gamma_gas = 1.4;
  constexpr double K         = 1; // p = K rho^gamma

  double
  pressure(const double rho)
  {
    return K * std::pow(rho, gamma_gas);
  }

  double
  sound_speed(const double rho)
  {
    return std::sqrt(gamma_gas * pressure(rho) / rho);
  }

  struct State
  {
    double density, velocity;
  };

  /// The exact solution of the isentropic Riemann problem.
  class ExactIsentropicRiemann
  {
  public:
    ExactIsentropicRiemann(const State &left, const State &right)
      : l(left)
      , r(right)
    {
      // u*(rho*) from each side; the left one falls, the right one rises
      // with rho*: bisection on their difference (in log rho).
      double lo = 1e-8, hi = 1e3;
      for (unsigned int k = 0; k < 200; ++k)
        {
          const double mid = std::sqrt(lo * hi);
          if (left_velocity(mid) > right_velocity(mid))
            lo = mid;
          else
            hi = mid;
        }
      star_density = std::sqrt(lo * hi);
      star_velocity =
        0.5 * (left_velocity(star_density) + right_velocity(star_density));
    }

    double star_density, star_velocity;

    /// The speed of the left shock (only if rho* > rho_L).
    double
    left_shock_speed() const
    {
      return (star_density * star_velocity - l.density * l.velocity) /
             (star_density - l.density);
    }

    double
    right_shock_speed() const
    {
      return (star_density * star_velocity - r.density * r.velocity) /
             (star_density - r.density);
    }

    /// The state at x / t = s.
    State
    sample(const double s) const
    {
      const double c_star = sound_speed(star_density);
      const double g      = gamma_gas;
      if (s <= star_velocity)
        {
          if (star_density > l.density)
            return s < left_shock_speed() ? l :
                                            State{star_density, star_velocity};
          const double c_l = sound_speed(l.density);
          if (s <= l.velocity - c_l)
            return l;
          if (s >= star_velocity - c_star)
            return {star_density, star_velocity};
          // Inside the fan: u - c = s, u + 2c/(g-1) = u_L + 2 c_L/(g-1).
          const double u = 2 / (g + 1) * (c_l + (g - 1) / 2 * l.velocity + s);
          const double c = u - s;
          return {density_of_sound_speed(c), u};
        }
      if (star_density > r.density)
        return s > right_shock_speed() ? r : State{star_density, star_velocity};
      const double c_r = sound_speed(r.density);
      if (s >= r.velocity + c_r)
        return r;
      if (s <= star_velocity + c_star)
        return {star_density, star_velocity};
      const double u = 2 / (g + 1) * (-c_r + (g - 1) / 2 * r.velocity + s);
      const double c = s - u;
      return {density_of_sound_speed(c), u};
    }

  private:
    State l, r;

    static double
    density_of_sound_speed(const double c)
    {
      // c^2 = gamma K rho^(gamma - 1)
      return std::pow(c * c / (gamma_gas * K), 1 / (gamma_gas - 1));
    }

    // u* behind the left wave for a star density rho.
    double
    left_velocity(const double rho) const
    {
      if (rho > l.density)
        return l.velocity - std::sqrt((pressure(rho) - pressure(l.density)) *
                                      (rho - l.density) / (rho * l.density));
      return l.velocity -
             2 / (gamma_gas - 1) * (sound_speed(rho) - sound_speed(l.density));
    }

    double
    right_velocity(const double rho) const
    {
      if (rho > r.density)
        return r.velocity + std::sqrt((pressure(rho) - pressure(r.density)) *
                                      (rho - r.density) / (rho * r.density));
      return r.velocity +
             2 / (gamma_gas - 1) * (sound_speed(rho) - sound_speed(r.density));
    }
  };

  struct Result
  {
    std::vector<double> x, density, velocity;
    double              mass_change = 0, momentum = 0, time = 0;
  };

  // Run the gas alone on [0, 1] (along y in 2D, with 2 cells across) to
  // t_end; the gas's state at the nodes of the first column.
  template <int dim>
  Result
  run(const unsigned int n_cells,
      const std::string &density,
      const std::string &pressure_expression,
      const std::string &velocity,
      const double       t_end)
  {
    const std::string lower = dim == 1 ? "0" : "0, 0";
    const std::string upper = dim == 1 ? "1" : "0.02, 1";
    const std::string cells =
      dim == 1 ? std::to_string(n_cells) : "2, " + std::to_string(n_cells);
    const std::string text =
      "set Dimension = " + std::to_string(dim) +
      "\n"
      "subsection Mesh\n"
      "  set Box lower corner = " +
      lower + "\n  set Box upper corner = " + upper +
      "\n  set Subdivisions = " + cells +
      "\n"
      "end\n"
      "subsection Simulation\n"
      "  set Time step mode = fixed\n"
      "  set Time step = " +
      std::to_string(0.2 / n_cells / 2) + // Courant about 0.4
      "\n  set End time = " + std::to_string(t_end) +
      "\n"
      "end\n"
      "subsection Bodies\n"
      "  set Number of bodies = 0\n"
      "end\n"
      "subsection Gas\n"
      "  set Enabled = true\n"
      "  set Density = " +
      density + "\n  set Pressure = " + pressure_expression +
      "\n  set Initial velocity = " + velocity +
      "\n"
      "end\n"
      "subsection Output\n"
      "  set Progress = false\n"
      "end\n";
    Simulator<dim> simulator(Parameters::read_string(text, "."));
    const auto    *gas = dynamic_cast<const Multiphase::GasPhase<dim> *>(
      simulator.get_step_plugins().at(0).get());
    double initial_mass = -1;
    while (!simulator.finished())
      {
        simulator.advance();
        const std::vector<double> &values =
          simulator.get_step_record().plugin_values;
        if (initial_mass < 0)
          initial_mass = values.at(0);
      }
    // (The first step's row: the mass is carried unchanged from the
    // initial state by construction of the fluxes, so the first row is a
    // fair start.)
    Result                     result;
    const std::vector<double> &values =
      simulator.get_step_record().plugin_values;
    result.mass_change = std::abs(values.at(0) - initial_mass) / initial_mass;
    result.momentum    = values.at(dim == 1 ? 1 : 2) / (dim == 1 ? 1 : 0.02);
    result.time        = simulator.get_time();
    const auto &grid   = simulator.get_grid();
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      {
        const Point<dim> p = grid.node_position(i);
        if (dim > 1 && std::abs(p[0]) > 1e-12)
          continue;
        result.x.push_back(p[dim - 1]);
        result.density.push_back(gas->material_density()[i]);
        result.velocity.push_back(gas->velocity()[i][dim - 1]);
      }
    // Sort by position.
    std::vector<unsigned int> order(result.x.size());
    for (unsigned int k = 0; k < order.size(); ++k)
      order[k] = k;
    std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) {
      return result.x[a] < result.x[b];
    });
    Result sorted = result;
    for (unsigned int k = 0; k < order.size(); ++k)
      {
        sorted.x[k]        = result.x[order[k]];
        sorted.density[k]  = result.density[order[k]];
        sorted.velocity[k] = result.velocity[order[k]];
      }
    return sorted;
  }

  // L1 errors (trapezoidal weights h) of density and velocity.
  std::pair<double, double>
  errors(const Result &result, const ExactIsentropicRiemann &exact)
  {
    double             e_rho = 0, e_u = 0;
    const unsigned int n = result.x.size();
    for (unsigned int k = 0; k < n; ++k)
      {
        const double w = (k == 0 || k + 1 == n ? 0.5 : 1.0) / (n - 1);
        const State  s = exact.sample((result.x[k] - 0.5) / result.time);
        e_rho += w * std::abs(result.density[k] - s.density);
        e_u += w * std::abs(result.velocity[k] - s.velocity);
      }
    return {e_rho, e_u};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  // 1. Sod's densities on one isentrope.
  const std::string            density_text  = "x < 0.5 ? 1 : 0.125";
  const std::string            pressure_text = "(x < 0.5 ? 1 : 0.125)^1.4";
  const ExactIsentropicRiemann sod({1, 0}, {0.125, 0});
  std::cout << "exact: rho* = " << sod.star_density
            << ", u* = " << sod.star_velocity
            << ", shock speed = " << sod.right_shock_speed() << std::endl;
  const Result coarse = run<1>(100, density_text, pressure_text, "0", 0.15);
  const Result fine   = run<1>(200, density_text, pressure_text, "0", 0.15);
  const auto   e100   = errors(coarse, sod);
  const auto   e200   = errors(fine, sod);
  std::cout << "L1 errors, 100 cells: density " << e100.first << ", velocity "
            << e100.second << "; 200 cells: " << e200.first << ", "
            << e200.second << std::endl;
  deallog << "density error on 100 cells below 0.02: "
          << yes_no(e100.first < 0.02) << std::endl;
  deallog << "density error falls as a first-order scheme's (ratio 1.3-2.2): "
          << yes_no(e100.first / e200.first > 1.3 &&
                    e100.first / e200.first < 2.2)
          << std::endl;
  deallog << "velocity error falls as a first-order scheme's (ratio 1.3-2.2): "
          << yes_no(e100.second / e200.second > 1.3 &&
                    e100.second / e200.second < 2.2)
          << std::endl;
  // The plateau: the nodes between the rarefaction's tail and the shock,
  // away from both by 0.05.
  {
    const double t    = fine.time;
    const double tail = 0.5 +
                        (sod.star_velocity - sound_speed(sod.star_density)) * t,
                 shock = 0.5 + sod.right_shock_speed() * t;
    double worst       = 0;
    for (unsigned int k = 0; k < fine.x.size(); ++k)
      if (fine.x[k] > tail + 0.05 && fine.x[k] < shock - 0.05)
        worst =
          std::max(worst, std::abs(fine.density[k] / sod.star_density - 1));
    // The steepest drop of the density beyond the rarefaction.
    unsigned int steepest = 1;
    double       drop     = -1;
    for (unsigned int k = 1; k < fine.x.size(); ++k)
      if (fine.x[k] > tail && fine.density[k - 1] - fine.density[k] > drop)
        {
          drop     = fine.density[k - 1] - fine.density[k];
          steepest = k;
        }
    const double shock_at = 0.5 * (fine.x[steepest - 1] + fine.x[steepest]);
    std::cout << "plateau's largest relative density error " << worst
              << "; shock at " << shock_at << " (exact " << shock << ")"
              << std::endl;
    deallog << "plateau at the exact star density (1 %): "
            << yes_no(worst < 0.01) << std::endl;
    deallog << "shock within two cells of the exact position: "
            << yes_no(std::abs(shock_at - shock) < 2.0 / 200) << std::endl;
  }
  // Mass and momentum; the walls push with p_L and p_R.
  {
    const double expected = (pressure(1) - pressure(0.125)) * fine.time;
    std::cout << "mass change " << fine.mass_change << ", momentum "
              << fine.momentum << " (walls: " << expected << ")" << std::endl;
    deallog << "mass exact (1e-13): " << yes_no(fine.mass_change < 1e-13)
            << std::endl;
    deallog << "momentum = the walls' impulse (1e-10): "
            << yes_no(std::abs(fine.momentum - expected) < 1e-10 * expected)
            << std::endl;
  }

  // 2. Two streams colliding.
  {
    const ExactIsentropicRiemann collision({1, 1}, {1, -1});
    const Result                 streams =
      run<1>(200, "1", "1", "x < 0.5 ? 1 : (x > 0.5 ? -1 : 0)", 0.1);
    const double t = streams.time, shock = collision.right_shock_speed() * t;
    double       worst = 0, middle_velocity = 0, sum = 0, front = 0;
    unsigned int n_between = 0;
    for (unsigned int k = 0; k < streams.x.size(); ++k)
      {
        const double d = std::abs(streams.x[k] - 0.5);
        if (d < shock - 0.03)
          {
            worst =
              std::max(worst,
                       std::abs(streams.density[k] / collision.star_density -
                                1));
            sum += streams.density[k];
            ++n_between;
          }
        if (d < 1e-12)
          middle_velocity = streams.velocity[k];
        // The right shock: where the density last exceeds the mean of the
        // two states.
        if (streams.x[k] > 0.5 &&
            streams.density[k] > 0.5 * (1 + collision.star_density))
          front = streams.x[k];
      }
    const double mean = sum / n_between;
    std::cout << "collision: exact rho* = " << collision.star_density
              << ", u* = " << collision.star_velocity << ", shock speed "
              << collision.right_shock_speed() << "; between the shocks the "
              << "mean density " << mean << ", largest node-wise error "
              << worst << " (an odd-even oscillation); right shock at " << front
              << " (exact " << 0.5 + shock << "); middle velocity "
              << middle_velocity << std::endl;
    deallog << "between the shocks the mean density is the exact star "
               "density (1 %): "
            << yes_no(std::abs(mean / collision.star_density - 1) < 0.01)
            << std::endl;
    deallog << "the shocks within two cells of the exact position: "
            << yes_no(std::abs(front - 0.5 - shock) < 2.0 / 200) << std::endl;
    deallog << "the middle at rest (1e-12): "
            << yes_no(std::abs(middle_velocity) < 1e-12) << std::endl;
  }

  // 3. Along y in 2D.
  {
    const Result along_y    = run<2>(100,
                                  "y < 0.5 ? 1 : 0.125",
                                  "(y < 0.5 ? 1 : 0.125)^1.4",
                                  "0; 0",
                                  0.15);
    double       difference = 0;
    for (unsigned int k = 0; k < coarse.x.size(); ++k)
      difference =
        std::max({difference,
                  std::abs(along_y.density[k] - coarse.density[k]),
                  std::abs(along_y.velocity[k] - coarse.velocity[k])});
    std::cout << "2D along y against 1D: largest difference " << difference
              << std::endl;
    deallog << "2D tube along y equals the 1D tube (1e-12): "
            << yes_no(along_y.x.size() == coarse.x.size() && difference < 1e-12)
            << std::endl;
  }
}
