// Sod's shock tube (G. A. Sod, J. Comput. Phys. 27 (1978) 1-31) for the
// Eulerian gas alone (Multiphase::GasDynamics on the nodes' control
// volumes), against the exact solution of the Riemann problem (Toro,
// "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
// 2009, chapter 4: the star pressure by Newton's method on eq. 4.5, the
// waves' speeds and the rarefaction fan of eqs. 4.53-4.56).
//  - [0, 1], diaphragm at 0.5: left rho = 1, p = 1, right rho = 0.125,
//    p = 0.1, at rest, gamma = 1.4, t = 0.2, walls at both ends (the waves
//    stay inside [0.26, 0.85] until then).
//  - L1 errors of density, velocity and pressure on 100 and 200 cells:
//    a first-order scheme converges with h^1 in smooth parts and between
//    h^(1/2) (a contact, smeared over a width growing as sqrt(h t)) and h^1
//    (a shock) at discontinuities, so the error on 200 cells is 1/2^(1/2)
//    to 1/2 of the error on 100: checked, the ratio between 1.4 and 2.1;
//    and, as a coarse bound that a wrong wave speed or star state exceeds
//    several times, the density error below 0.02 on 100 cells.
//  - Mass and energy exact (round-off), momentum (p_left - p_right) t from
//    the walls' pressure, to 1e-8: the first-order scheme's smeared
//    rarefaction reaches the left wall at the 1e-9 level on 100 cells
//    (1e-15 on 200).
//  - The same tube on a 2D mesh of 100 x 2 cells and a 3D mesh of
//    100 x 2 x 1 with the same 800 steps: every row of nodes equals the
//    1D solution (round-off).
//  - A gas at rest at uniform pressure on a randomly distorted 2D mesh
//    stays at rest for 1000 steps (the faces of every control volume
//    close).

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/multiphase/gas_dynamics.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  constexpr double gamma_air = 1.4;

  struct Side
  {
    double density, velocity, pressure;
  };

  /// Toro's exact Riemann solver (ideal gas): the state at x / t = s.
  class ExactRiemann
  {
  public:
    ExactRiemann(const Side &left, const Side &right)
      : l(left)
      , r(right)
    {
      cl = std::sqrt(gamma_air * l.pressure / l.density);
      cr = std::sqrt(gamma_air * r.pressure / r.density);
      // Newton on f(p) = f_L(p) + f_R(p) + u_R - u_L (eq. 4.5).
      p_star = 0.5 * (l.pressure + r.pressure);
      for (unsigned int k = 0; k < 100; ++k)
        {
          double fl, dl, fr, dr;
          f(p_star, l, cl, fl, dl);
          f(p_star, r, cr, fr, dr);
          const double change = (fl + fr + r.velocity - l.velocity) / (dl + dr);
          p_star              = std::max(1e-12, p_star - change);
          if (std::abs(change) < 1e-15 * p_star)
            break;
        }
      double fl, dl, fr, dr;
      f(p_star, l, cl, fl, dl);
      f(p_star, r, cr, fr, dr);
      u_star = 0.5 * (l.velocity + r.velocity) + 0.5 * (fr - fl);
    }

    Side
    sample(const double s) const
    {
      const double g = gamma_air;
      if (s <= u_star)
        {
          if (p_star > l.pressure) // left shock (eq. 4.52)
            {
              const double ratio = p_star / l.pressure;
              const double speed =
                l.velocity -
                cl * std::sqrt((g + 1) / (2 * g) * ratio + (g - 1) / (2 * g));
              if (s <= speed)
                return l;
              const double rho = l.density * (ratio + (g - 1) / (g + 1)) /
                                 ((g - 1) / (g + 1) * ratio + 1);
              return {rho, u_star, p_star};
            }
          // left rarefaction (eqs. 4.53-4.56)
          const double c_star =
            cl * std::pow(p_star / l.pressure, (g - 1) / (2 * g));
          if (s <= l.velocity - cl)
            return l;
          if (s >= u_star - c_star)
            return {l.density * std::pow(p_star / l.pressure, 1 / g),
                    u_star,
                    p_star};
          const double factor =
            2 / (g + 1) + (g - 1) / ((g + 1) * cl) * (l.velocity - s);
          return {l.density * std::pow(factor, 2 / (g - 1)),
                  2 / (g + 1) * (cl + (g - 1) / 2 * l.velocity + s),
                  l.pressure * std::pow(factor, 2 * g / (g - 1))};
        }
      if (p_star > r.pressure) // right shock
        {
          const double ratio = p_star / r.pressure;
          const double speed =
            r.velocity +
            cr * std::sqrt((g + 1) / (2 * g) * ratio + (g - 1) / (2 * g));
          if (s >= speed)
            return r;
          const double rho = r.density * (ratio + (g - 1) / (g + 1)) /
                             ((g - 1) / (g + 1) * ratio + 1);
          return {rho, u_star, p_star};
        }
      const double c_star =
        cr * std::pow(p_star / r.pressure, (g - 1) / (2 * g));
      if (s >= r.velocity + cr)
        return r;
      if (s <= u_star + c_star)
        return {r.density * std::pow(p_star / r.pressure, 1 / g),
                u_star,
                p_star};
      const double factor =
        2 / (g + 1) - (g - 1) / ((g + 1) * cr) * (r.velocity - s);
      return {r.density * std::pow(factor, 2 / (g - 1)),
              2 / (g + 1) * (-cr + (g - 1) / 2 * r.velocity + s),
              r.pressure * std::pow(factor, 2 * g / (g - 1))};
    }

    double p_star, u_star;

  private:
    Side   l, r;
    double cl, cr;

    // f_K and its derivative (eqs. 4.6, 4.7, 4.37).
    static void
    f(const double p,
      const Side  &k,
      const double c,
      double      &value,
      double      &derivative)
    {
      const double g = gamma_air;
      if (p > k.pressure)
        {
          const double a = 2 / ((g + 1) * k.density);
          const double b = (g - 1) / (g + 1) * k.pressure;
          const double q = std::sqrt(a / (p + b));
          value          = (p - k.pressure) * q;
          derivative     = q * (1 - 0.5 * (p - k.pressure) / (b + p));
        }
      else
        {
          value =
            2 * c / (g - 1) * (std::pow(p / k.pressure, (g - 1) / (2 * g)) - 1);
          derivative =
            1 / (k.density * c) * std::pow(p / k.pressure, -(g + 1) / (2 * g));
        }
    }
  };

  const Side       left{1.0, 0.0, 1.0}, right{0.125, 0.0, 0.1};
  constexpr double end_time = 0.2;

  template <int dim>
  struct Run
  {
    std::vector<double>         x, density, velocity, pressure, volume;
    std::array<double, dim + 2> before, after;
    unsigned int                n_steps = 0;
  };

  template <int dim>
  Run<dim>
  run_tube(const unsigned int n_cells,
           const unsigned int order,
           const unsigned int n_fixed_steps = 0)
  {
    MeshParameters mesh;
    mesh.lower_corner.assign(dim, 0.0);
    mesh.upper_corner.assign(dim, 1.0);
    if (dim > 1)
      mesh.upper_corner[1] = 2.0 / n_cells;
    if (dim > 2)
      mesh.upper_corner[2] = 1.0 / n_cells;
    mesh.subdivisions.assign(dim, 1);
    mesh.subdivisions[0] = n_cells;
    if (dim > 1)
      mesh.subdivisions[1] = 2;
    const BackgroundGrid<dim>       grid(mesh, ".", MPI_COMM_WORLD);
    const Multiphase::DualMesh<dim> dual(grid);
    using Gas = Multiphase::GasDynamics<dim>;
    Gas gas(grid, dual, gamma_air, {}, order);
    gas.set_state([](const Point<dim> &x) {
      typename Gas::State w;
      const Side         &side = (x[0] < 0.5 ? left : right);
      w.density                = side.density;
      w.pressure               = side.pressure;
      return w;
    });
    Run<dim> result;
    result.before = gas.totals();
    double time   = 0;
    if (n_fixed_steps > 0)
      for (; result.n_steps < n_fixed_steps; ++result.n_steps)
        {
          const double dt = end_time / n_fixed_steps;
          AssertThrow(dt <= gas.stable_time_step(1.0), ExcInternalError());
          gas.advance(dt);
        }
    else
      while (time < end_time - 1e-14)
        {
          const double dt =
            std::min(gas.stable_time_step(0.5), end_time - time);
          gas.advance(dt);
          time += dt;
          ++result.n_steps;
        }
    result.after = gas.totals();
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      {
        const auto w = gas.state(i);
        result.x.push_back(grid.node_position(i)[0]);
        result.density.push_back(w.density);
        result.velocity.push_back(w.velocity[0]);
        result.pressure.push_back(w.pressure);
        result.volume.push_back(dual.volume(i));
        // Every node's velocity across the tube must be zero.
        for (unsigned int d = 1; d < dim; ++d)
          AssertThrow(std::abs(w.velocity[d]) < 1e-12, ExcInternalError());
      }
    return result;
  }

  /// L1 errors of density, velocity, pressure against the exact solution.
  template <int dim>
  std::array<double, 3>
  l1_errors(const Run<dim> &run)
  {
    const ExactRiemann    exact(left, right);
    std::array<double, 3> errors{};
    double                total = 0;
    for (unsigned int i = 0; i < run.x.size(); ++i)
      {
        const Side e = exact.sample((run.x[i] - 0.5) / end_time);
        errors[0] += run.volume[i] * std::abs(run.density[i] - e.density);
        errors[1] += run.volume[i] * std::abs(run.velocity[i] - e.velocity);
        errors[2] += run.volume[i] * std::abs(run.pressure[i] - e.pressure);
        total += run.volume[i];
      }
    for (double &e : errors)
      e /= total;
    return errors;
  }

  /// The largest difference of a multi-dimensional run's nodes from the
  /// 1D run's node at the same x.
  template <int dim>
  double
  difference_from_1d(const Run<dim> &run, const Run<1> &line)
  {
    double largest = 0;
    for (unsigned int i = 0; i < run.x.size(); ++i)
      for (unsigned int j = 0; j < line.x.size(); ++j)
        if (std::abs(run.x[i] - line.x[j]) < 1e-12)
          largest = std::max({largest,
                              std::abs(run.density[i] - line.density[j]),
                              std::abs(run.velocity[i] - line.velocity[j]),
                              std::abs(run.pressure[i] - line.pressure[j])});
    return largest;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const ExactRiemann exact(left, right);
  std::cout << "exact star state: p* = " << exact.p_star
            << ", u* = " << exact.u_star << std::endl;
  // Toro 2009, Table 4.3, test 1 (the same problem): p* = 0.30313,
  // u* = 0.92745.
  deallog << "exact solver: p* = 0.30313, u* = 0.92745 (Toro, Table 4.3): "
          << yes_no(std::abs(exact.p_star - 0.30313) < 1e-5 &&
                    std::abs(exact.u_star - 0.92745) < 1e-5)
          << std::endl;

  std::array<double, 3> first_order{};
  for (const unsigned int order : {1u, 2u})
    {
      deallog << "order " << order << ":" << std::endl;
      std::cout << "order " << order << ":" << std::endl;
      const Run<1>                coarse  = run_tube<1>(100, order);
      const Run<1>                fine    = run_tube<1>(200, order);
      const std::array<double, 3> e1      = l1_errors(coarse);
      const std::array<double, 3> e2      = l1_errors(fine);
      const char                 *names[] = {"density", "velocity", "pressure"};
      // The profiles, for doc/multiphase/plot_sod.py (doc/multiphase.md).
      for (const Run<1> *run : {&coarse, &fine})
        {
          std::ofstream csv("sod-" + std::to_string(order) + "-" +
                            std::to_string(run->x.size() - 1) + ".csv");
          csv << "x,density,velocity,pressure,exact_density,exact_velocity,"
                 "exact_pressure\n"
              << std::setprecision(10);
          for (unsigned int i = 0; i < run->x.size(); ++i)
            {
              const Side e = exact.sample((run->x[i] - 0.5) / end_time);
              csv << run->x[i] << ',' << run->density[i] << ','
                  << run->velocity[i] << ',' << run->pressure[i] << ','
                  << e.density << ',' << e.velocity << ',' << e.pressure
                  << '\n';
            }
        }
      for (unsigned int k = 0; k < 3; ++k)
        {
          std::cout << names[k] << ": L1 error " << e1[k] << " (100 cells), "
                    << e2[k] << " (200 cells), observed order "
                    << std::log2(e1[k] / e2[k]) << std::endl;
          deallog << names[k]
                  << ": L1 error falls by 1.4 to 2.1 from 100 to 200 cells: "
                  << yes_no(e1[k] / e2[k] > 1.4 && e1[k] / e2[k] < 2.1)
                  << std::endl;
        }
      if (order == 1)
        deallog << "density L1 error on 100 cells below 0.02: "
                << yes_no(e1[0] < 0.02) << std::endl;
      else
        deallog << "second order: every L1 error on 100 cells below 0.6 of the "
                   "first-order one: "
                << yes_no(e1[0] < 0.6 * first_order[0] &&
                          e1[1] < 0.6 * first_order[1] &&
                          e1[2] < 0.6 * first_order[2])
                << std::endl;

      for (const Run<1> *run : {&coarse, &fine})
        {
          const double mass     = std::abs(run->after[0] - run->before[0]);
          const double energy   = std::abs(run->after[2] - run->before[2]);
          const double momentum = run->after[1] - run->before[1];
          std::cout << run->n_steps << " steps: mass change " << mass
                    << ", energy change " << energy << ", momentum " << momentum
                    << " (0.18 + " << momentum - 0.9 * end_time << ")"
                    << std::endl;
          deallog << "mass and energy exact, momentum (p_left - p_right) t: "
                  << yes_no(mass < 1e-13 * run->before[0] &&
                            energy < 1e-13 * run->before[2] &&
                            std::abs(momentum - 0.9 * end_time) < 1e-8)
                  << std::endl;
        }

      // With the same steps (the 3D tube's stable step is about a third of
      // the 1D tube's: its nodes have faces in three directions).
      const unsigned int n_steps = 800;
      const Run<1>       line    = run_tube<1>(100, order, n_steps);
      const double       d2 =
        difference_from_1d(run_tube<2>(100, order, n_steps), line);
      const double d3 =
        difference_from_1d(run_tube<3>(100, order, n_steps), line);
      std::cout << "2D and 3D tubes against 1D: " << d2 << ", " << d3
                << std::endl;
      deallog << "2D (100 x 2) and 3D (100 x 2 x 1) tubes equal the 1D tube: "
              << yes_no(d2 < 1e-12 && d3 < 1e-12) << std::endl;
      if (order == 1)
        first_order = e1;
    }

  {
    MeshParameters mesh;
    mesh.lower_corner.assign(2, 0.0);
    mesh.upper_corner.assign(2, 1.0);
    mesh.subdivisions.assign(2, 16);
    mesh.random_distortion = 0.25;
    const BackgroundGrid<2>       grid(mesh, ".", MPI_COMM_WORLD);
    const Multiphase::DualMesh<2> dual(grid);
    Multiphase::GasDynamics<2>    gas(grid, dual, gamma_air, {});
    gas.set_state([](const Point<2> &) {
      Multiphase::GasDynamics<2>::State w;
      w.density  = 1.2;
      w.pressure = 1.0e5;
      return w;
    });
    const double dt      = gas.stable_time_step(0.5);
    double       largest = 0;
    for (unsigned int step = 0; step < 1000; ++step)
      gas.advance(dt);
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      {
        const auto w = gas.state(i);
        largest      = std::max({largest,
                                 w.velocity.norm() / std::sqrt(1.4e5 / 1.2),
                                 std::abs(w.pressure / 1.0e5 - 1),
                                 std::abs(w.density / 1.2 - 1)});
      }
    std::cout << "rest on a distorted mesh, 1000 steps: largest change "
              << largest << std::endl;
    deallog << "a gas at rest on a distorted mesh stays at rest (1e-12): "
            << yes_no(largest < 1e-12) << std::endl;
  }
}
