// A contact law defined in this file, as a user would write one
// (doc/architecture.md, "How to add a contact law"): 'test stick' makes two
// velocity fields that meet at a node move together there (both take the
// centre-of-mass velocity, on u^n and on u^L), registered here with
// DCMPM_REGISTER_CONTACT_LAW and selected by `Contact/Normal contact`.
// Two 1D bars, the left one moving at 1 m/s onto the right one at rest,
// each with its own velocity field (`Contact/Model = frictionless`):
//  - the law is created once and called at its stages in the documented
//    order every step (its particle sums with the fields' P2G done, its
//    forces, the correction of u^n with each field's projected u^n, the
//    correction of u^L), nothing else of it;
//  - its correction acts: with it the bars do not pass through each other
//    (the gap between them stays positive), with a law that corrects
//    nothing ('test none', also registered here) the fields never meet and
//    the left bar runs through the right one in free flight (the gap closes
//    by 1 m/s * 0.4 s and turns negative);
//  - momentum is conserved (to round-off: the correction is an exchange of
//    momentum at each node), and its history column reaches the simulator.

#include <dcmpm/contact/interface.h>
#include <dcmpm/fields/velocity_fields.h>
#include <dcmpm/simulator/simulator.h>
#include <dcmpm/transfer/node_fields.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // What the laws saw, in order.
  std::vector<std::string> calls;

  template <int dim>
  class TestNone : public FieldInteraction::Interface<dim>
  {
  public:
    void
    initialize(const Parameters &,
               VelocityFields<dim> &fields,
               NodeFields<dim> &) override
    {
      calls.push_back("initialize " + std::to_string(fields.n_fields()));
      // The corrected u^n in a node field of its own: the u^L solve and
      // the positions start from it, the particles' velocity change from
      // the projected u^n (so they receive the impulse of the correction).
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        {
          NodeFields<dim>   &f = fields.field(k);
          const unsigned int index =
            f.template declare_field<Tensor<1, dim>>("stuck_velocity",
                                                     NodeFieldFlags::none);
          fields.set_corrected_velocity(k,
                                        &f.template field<Tensor<1, dim>>(
                                          index));
          corrected.push_back(index);
        }
    }

    void
    add_particle_sums(VelocityFields<dim> &fields,
                      const BackgroundGrid<dim> &,
                      const Transfer<dim> &,
                      const ParticleStore<dim> &,
                      const std::vector<double> &,
                      const std::vector<unsigned char> &) override
    {
      // Every field has its P2G mass by now.
      bool all = true;
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        all = all && field_mass(fields.field(k)) > 0;
      calls.push_back(all ? "sums" : "sums without mass");
    }

    void
    add_forces(VelocityFields<dim> &) override
    {
      calls.push_back("forces");
    }

    void
    correct_velocities(VelocityFields<dim> &fields,
                       const BoundaryConditions<dim> &,
                       const double) override
    {
      // u^n is each field's projection p / m.
      bool projected = true;
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        {
          const NodeFields<dim> &f = fields.field(k);
          for (unsigned int i = 0; i < f.mass.size(); ++i)
            if (f.mass[i] > 0)
              projected = projected &&
                          (f.velocity[i] - f.momentum[i] / f.mass[i]).norm() <=
                            1e-14 * f.velocity[i].norm();
        }
      calls.push_back(projected ? "u^n" : "u^n not projected");
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        fields.field(k).template field<Tensor<1, dim>>(corrected[k]) =
          fields.field(k).velocity;
      correct(
        fields,
        [this](NodeFields<dim> & f) -> auto & {
          return f.template field<Tensor<1, dim>>(corrected[0]);
        });
    }

    double
    correct_lagrangian_velocities(VelocityFields<dim> &fields,
                                  const BoundaryConditions<dim> &,
                                  const double,
                                  const double) override
    {
      calls.push_back("u^L");
      correct(
        fields,
        [](NodeFields<dim> & f) -> auto & { return f.lagrangian_velocity; });
      return 0;
    }

    std::vector<std::string>
    history_columns() const override
    {
      return {"stuck_nodes"};
    }

    std::vector<double>
    history_values(const MPI_Comm) const override
    {
      return {static_cast<double>(n_stuck)};
    }

  protected:
    virtual bool
    sticks() const
    {
      return false;
    }

  private:
    unsigned int              n_stuck = 0;
    std::vector<unsigned int> corrected;

    static double
    field_mass(const NodeFields<dim> &f)
    {
      double m = 0;
      for (const double m_i : f.mass)
        m += m_i;
      return m;
    }

    // Both fields at a shared node take the centre-of-mass velocity.
    template <typename Select>
    void
    correct(VelocityFields<dim> &fields, const Select &velocity_of)
    {
      if (!sticks())
        return;
      n_stuck                    = 0;
      NodeFields<dim>   &a       = fields.field(0);
      NodeFields<dim>   &b       = fields.field(1);
      const unsigned int n_nodes = a.mass.size();
      for (unsigned int i = 0; i < n_nodes; ++i)
        if (a.mass[i] > 0 && b.mass[i] > 0)
          {
            const Tensor<1, dim> u_cm =
              (a.mass[i] * velocity_of(a)[i] + b.mass[i] * velocity_of(b)[i]) /
              (a.mass[i] + b.mass[i]);
            velocity_of(a)[i] = u_cm;
            velocity_of(b)[i] = u_cm;
            ++n_stuck;
          }
    }
  };

  template <int dim>
  class TestStick : public TestNone<dim>
  {
  protected:
    bool
    sticks() const override
    {
      return true;
    }
  };

  DCMPM_REGISTER_CONTACT_LAW(TestNone, "test none", "corrects nothing (test)")
  DCMPM_REGISTER_CONTACT_LAW(TestStick,
                             "test stick",
                             "fields that meet move together (test)")

  const std::string case_text = "set Dimension = 1\n"
                                "subsection Mesh\n"
                                "  set Box lower corner = 0\n"
                                "  set Box upper corner = 1\n"
                                "  set Subdivisions = 20\n"
                                "end\n"
                                "subsection Simulation\n"
                                "  set End time = 0.4\n"
                                "  set Time step = 1e-3\n"
                                "end\n"
                                "subsection Bodies\n"
                                "  set Number of bodies = 2\n"
                                "end\n"
                                "subsection Body 0\n"
                                "  set Region = box\n"
                                "  set Box lower corner = 0.1\n"
                                "  set Box upper corner = 0.3\n"
                                "  set Density = 1\n"
                                "  set Initial velocity = 1\n"
                                "  subsection Linear elastic\n"
                                "    set Young's modulus = 100\n"
                                "    set Poisson's ratio = 0\n"
                                "  end\n"
                                "end\n"
                                "subsection Body 1\n"
                                "  set Region = box\n"
                                "  set Box lower corner = 0.35\n"
                                "  set Box upper corner = 0.55\n"
                                "  set Density = 1\n"
                                "  subsection Linear elastic\n"
                                "    set Young's modulus = 100\n"
                                "    set Poisson's ratio = 0\n"
                                "  end\n"
                                "end\n"
                                "subsection Contact\n"
                                "  set Model = frictionless\n"
                                "end\n"
                                "subsection Output\n"
                                "  set Progress = false\n"
                                "end\n";

  struct Result
  {
    double       initial_gap = 0, smallest_gap = 1, final_gap = 0;
    double       momentum_change = 0;
    unsigned int most_stuck      = 0;
  };

  // The gap between the right end of body 0 and the left end of body 1.
  double
  gap(const ParticleStore<1> &particles)
  {
    double right = -1, left = 2;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.body[p] == 0)
        right = std::max(right, particles.position[p][0]);
      else
        left = std::min(left, particles.position[p][0]);
    return left - right;
  }

  Result
  run(const std::string &law)
  {
    Simulator<1> simulator(Parameters::read_string(
      case_text + "subsection Contact\n  set Normal contact = " + law +
      "\nend\n"));
    Result       r;
    const double p0 = simulator.get_energies().momentum[0];
    r.initial_gap   = gap(simulator.get_particles());
    while (!simulator.finished())
      {
        simulator.advance();
        r.smallest_gap =
          std::min(r.smallest_gap, gap(simulator.get_particles()));
        r.most_stuck = std::max(r.most_stuck,
                                static_cast<unsigned int>(
                                  simulator.history_value("stuck_nodes")));
      }
    r.final_gap = gap(simulator.get_particles());
    r.momentum_change =
      std::abs(simulator.get_energies().momentum[0] - p0) / p0;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::string names = FieldInteraction::Registry::names();
  deallog << "the two laws are registered next to the built-in ones: "
          << yes_no(names.find("test stick") != std::string::npos &&
                    names.find("test none") != std::string::npos &&
                    names.find("velocity correction") != std::string::npos)
          << std::endl;

  calls.clear();
  const Result stick = run("test stick");
  // initialize once, then four stages per step, 400 steps.
  bool in_order = calls.size() == 1 + 4 * 400 && calls[0] == "initialize 2";
  const std::vector<std::string> step = {"sums", "forces", "u^n", "u^L"};
  for (unsigned int s = 0; in_order && s < 400; ++s)
    for (unsigned int j = 0; j < 4; ++j)
      in_order = in_order && calls[1 + 4 * s + j] == step[j];
  std::cout << "calls: " << calls.size() << ", first step:";
  for (unsigned int j = 0; j < 5 && j < calls.size(); ++j)
    std::cout << ' ' << calls[j];
  std::cout << std::endl;
  deallog << "initialized once with two fields; every step: its sums after "
             "the fields' P2G, its forces, u^n (projected) and u^L: "
          << yes_no(in_order) << std::endl;

  const Result none = run("test none");
  std::cout << "stick: smallest gap " << stick.smallest_gap << ", final gap "
            << stick.final_gap << ", momentum change " << stick.momentum_change
            << ", most stuck nodes " << stick.most_stuck << "; none: final gap "
            << none.final_gap << std::endl;
  deallog << "with its correction the bars do not pass through each other "
             "(gap > 0), and its column counts shared nodes: "
          << yes_no(stick.smallest_gap > 0 && stick.most_stuck > 0)
          << std::endl;
  // Without it the left bar flies freely (stress-free, in uniform motion):
  // its end moves by 1 m/s * 0.4 s exactly, to round-off.
  deallog << "without a correction the left bar runs through the right one "
             "(the gap closes by 0.4 m, 1e-12): "
          << yes_no(std::abs(none.final_gap - (none.initial_gap - 0.4)) <
                      1e-12 &&
                    none.final_gap < 0 && none.most_stuck == 0)
          << std::endl;
  deallog << "momentum conserved with the correction (1e-12): "
          << yes_no(stick.momentum_change < 1e-12) << std::endl;
}
