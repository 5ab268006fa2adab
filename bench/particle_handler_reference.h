#ifndef dcmpm_bench_particle_handler_reference_h
#define dcmpm_bench_particle_handler_reference_h
// The benchmark's deal.II reference: the same elastic step on deal.II's
// Particles::ParticleHandler with FEPointEvaluation, written the way
// deal.II's tutorials would (dcmpm_bench.cc runs it beside dcmpm).

#include <deal.II/base/timer.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/matrix_free/fe_point_evaluation.h>
#include <deal.II/particles/particle_handler.h>

#include <cmath>
#include <vector>

#include "bench_result.h"
#include "hand_written.h"

namespace bench
{
  using namespace dealii;

  // deal.II's ParticleHandler with FEPointEvaluation. Properties:
  // velocity (dim), stress (dim * dim), mass, volume.
  template <int dim>
  Result
  run_particle_handler(const unsigned int cells,
                       const unsigned int steps,
                       const double       distortion)
  {
    Triangulation<dim> tria;
    GridGenerator::subdivided_hyper_cube(tria, cells);
    if (distortion > 0)
      GridTools::distort_random(distortion, tria, true);
    const MappingQ1<dim> mapping;
    const FESystem<dim>  fe(FE_Q<dim>(1), dim);
    DoFHandler<dim>      dof_handler(tria);
    dof_handler.distribute_dofs(fe);

    constexpr unsigned int          n_properties = dim + dim * dim + 2;
    Particles::ParticleHandler<dim> particles(tria, mapping, n_properties);
    {
      const unsigned int per_direction = cells;
      const unsigned int total = Utilities::fixed_power<dim>(per_direction);
      std::vector<Point<dim>> points(total);
      for (unsigned int k = 0; k < total; ++k)
        {
          unsigned int rest = k;
          for (unsigned int d = 0; d < dim; ++d)
            {
              points[k][d] =
                0.25 + (rest % per_direction + 0.5) * (0.5 / per_direction);
              rest /= per_direction;
            }
        }
      particles.insert_particles(points);
      const double volume = Utilities::fixed_power<dim>(0.5 / cells);
      for (auto &particle : particles)
        {
          const ArrayView<double> p = particle.get_properties();
          for (unsigned int k = 0; k < n_properties; ++k)
            p[k] = 0;
          p[0] = 0.1 * std::sin(3.14 * particle.get_location()[0]);
          p[dim + dim * dim]     = density * volume;
          p[dim + dim * dim + 1] = volume;
        }
    }

    const unsigned int n = dof_handler.n_dofs();
    Vector<double> mass(n), momentum(n), force(n), velocity(n), lagrangian(n);
    FEPointEvaluation<dim, dim>          evaluator(mapping,
                                          fe,
                                          update_values | update_gradients);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<double>                  local(fe.n_dofs_per_cell()),
      local2(fe.n_dofs_per_cell());
    std::vector<Point<dim>> unit_points;
    const double            dt = time_step(cells);
    const double            l = lambda(), m2 = 2 * mu();

    std::vector<Tensor<1, dim>> du, mean;
    // P2G of what was submitted at the particles of the current cell
    const auto integrate_into =
      [&](Vector<double>                        &target,
          const EvaluationFlags::EvaluationFlags flags) {
        evaluator.integrate(local, flags);
        for (unsigned int i = 0; i < dofs.size(); ++i)
          target[dofs[i]] += local[i];
      };

    // steps + 1 steps, the first untimed (as for dcmpm and the loop)
    Result result;
    for (unsigned int s = 0; s <= steps; ++s)
      {
        Timer timer;
        mass     = 0;
        momentum = 0;
        force    = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            const auto range = particles.particles_in_cell(cell);
            if (range.begin() == range.end())
              continue;
            unit_points.clear();
            for (const auto &particle : range)
              unit_points.push_back(particle.get_reference_location());
            evaluator.reinit(cell, unit_points);
            cell->get_dof_indices(dofs);
            // mass, in every component
            unsigned int q = 0;
            for (const auto &particle : range)
              {
                const auto     p = particle.get_properties();
                Tensor<1, dim> m;
                for (unsigned int d = 0; d < dim; ++d)
                  m[d] = p[dim + dim * dim];
                evaluator.submit_value(m, q++);
              }
            integrate_into(mass, EvaluationFlags::values);
            // momentum
            q = 0;
            for (const auto &particle : range)
              {
                const auto     p = particle.get_properties();
                Tensor<1, dim> mv;
                for (unsigned int d = 0; d < dim; ++d)
                  mv[d] = p[dim + dim * dim] * p[d];
                evaluator.submit_value(mv, q++);
              }
            integrate_into(momentum, EvaluationFlags::values);
            // internal force -V sigma : grad phi
            q = 0;
            for (const auto &particle : range)
              {
                const auto     p = particle.get_properties();
                Tensor<2, dim> vs;
                for (unsigned int c = 0; c < dim; ++c)
                  for (unsigned int d = 0; d < dim; ++d)
                    vs[c][d] = -p[dim + dim * dim + 1] * p[dim + c * dim + d];
                evaluator.submit_gradient(vs, q++);
              }
            integrate_into(force, EvaluationFlags::gradients);
          }
        for (unsigned int i = 0; i < n; ++i)
          if (mass[i] > 0)
            {
              velocity[i]   = momentum[i] / mass[i];
              lagrangian[i] = velocity[i] + dt * force[i] / mass[i];
            }
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            const auto range = particles.particles_in_cell(cell);
            if (range.begin() == range.end())
              continue;
            unit_points.clear();
            for (const auto &particle : range)
              unit_points.push_back(particle.get_reference_location());
            evaluator.reinit(cell, unit_points);
            cell->get_dof_indices(dofs);
            // du and the mean velocity at the particles, and grad u^L
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                local[i]  = lagrangian[dofs[i]] - velocity[dofs[i]];
                local2[i] = lagrangian[dofs[i]] + velocity[dofs[i]];
              }
            evaluator.evaluate(local, EvaluationFlags::values);
            du.resize(unit_points.size());
            for (unsigned int k = 0; k < du.size(); ++k)
              du[k] = evaluator.get_value(k);
            evaluator.evaluate(local2, EvaluationFlags::values);
            mean.resize(unit_points.size());
            for (unsigned int k = 0; k < mean.size(); ++k)
              mean[k] = evaluator.get_value(k);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              local[i] = lagrangian[dofs[i]];
            evaluator.evaluate(local, EvaluationFlags::gradients);
            unsigned int k = 0;
            for (auto &particle : range)
              {
                const ArrayView<double> p = particle.get_properties();
                const Tensor<2, dim>    L = evaluator.get_gradient(k);
                Point<dim>              x = particle.get_location();
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    p[d] += du[k][d];
                    x[d] += 0.5 * dt * mean[k][d];
                  }
                particle.set_location(x);
                Tensor<2, dim> sigma;
                for (unsigned int c = 0; c < dim; ++c)
                  for (unsigned int d = 0; d < dim; ++d)
                    sigma[c][d] = p[dim + c * dim + d];
                const Tensor<2, dim> D = 0.5 * (L + transpose(L));
                const Tensor<2, dim> W = 0.5 * (L - transpose(L));
                const Tensor<2, dim> rate =
                  l * trace(D) * unit_symmetric_tensor<dim>() + m2 * D +
                  W * sigma - sigma * W;
                for (unsigned int c = 0; c < dim; ++c)
                  for (unsigned int d = 0; d < dim; ++d)
                    p[dim + c * dim + d] += dt * rate[c][d];
                p[dim + dim * dim + 1] *= determinant(
                  Tensor<2, dim>(unit_symmetric_tensor<dim>()) + dt * L);
                ++k;
              }
          }
        particles.sort_particles_into_subdomains_and_cells();
        if (s > 0)
          result.add_step(timer.wall_time(), particles.n_global_particles());
      }
    return result;
  }
} // namespace bench

#endif
