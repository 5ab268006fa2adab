// A material model defined only in this file, registered by name and run
// without an edit anywhere else: the proof that the material plugins and the
// particle-field registry are open (doc/architecture.md walks through it).
//
// The model, 'stress free', keeps sigma = 0 (a pressureless dust) and
// declares one particle field of its own, the logarithmic volume strain
// ln(v_p / v_p^0) accumulated as sum over steps of ln det(I + dt L_p). What
// physics fixes:
//  - the model is listed by the 'Material' entry and selected per body;
//  - zero stress means zero internal force, so with lumped mass and no body
//    force the node velocity change is zero and every particle keeps its
//    initial velocity exactly, whatever the velocity field;
//  - the strain energy stays exactly zero;
//  - the declared field follows its particle through every re-sorting by
//    cell: it equals ln(v_p / v_p^0) of the same particle (the store updates
//    v_p by the same det(I + dt L_p)) to round-off, for particles that
//    crossed cells;
//  - the CFL step is CFL h / max(c + |u_p|) with the model's own signal
//    speed c;
//  - next to a linear elastic body far away (no shared nodes), the elastic
//    body's strain energy is at every step the same as in a run without the
//    dust body:
//    each body's particles get their own model's update;
//  - the new field is written to the particle VTU files and tables.

#include <dcmpm/material/interface.h>
#include <dcmpm/material/stress_update.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  template <int dim>
  class StressFree : public Material::Interface<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Signal speed",
                        "1",
                        Patterns::Double(0),
                        "The speed that sets the CFL step.");
    }

    void
    parse_parameters(ParameterHandler &prm,
                     const double,
                     const std::string &) override
    {
      signal_speed = prm.get_double("Signal speed");
    }

    void
    declare_particle_fields(ParticleStore<dim> &particles) override
    {
      volume_strain =
        particles.template declare_field<double>("volume_strain",
                                                 FieldKind::scalar,
                                                 FieldFlags::persistent |
                                                   FieldFlags::output,
                                                 0.0);
    }

    double
    max_signal_speed(const ParticleStore<dim> &particles,
                     const unsigned int        body) const override
    {
      double fastest = 0;
      for (unsigned int p = 0; p < particles.size(); ++p)
        if (particles.body[p] == body)
          fastest =
            std::max(fastest, signal_speed + particles.velocity[p].norm());
      return fastest;
    }

    double
    update_stresses(const Material::StressUpdateData<dim> &data,
                    const unsigned int                     body,
                    ParticleStore<dim> &particles) const override
    {
      std::vector<double> &strain =
        particles.template field<double>(volume_strain);
      return Material::for_each_particle(
        data,
        body,
        particles,
        [&](const unsigned int p, const Tensor<2, dim> &L, const double) {
          strain[p] +=
            std::log(determinant(unit_symmetric_tensor<dim>() + data.dt * L));
          return 0.0;
        });
    }

  private:
    double       signal_speed  = 1;
    unsigned int volume_strain = 0;
  };

  DCMPM_REGISTER_MATERIAL_MODEL(StressFree,
                                "stress free",
                                "No stress (a test model).")


  std::string
  read(const std::string &name)
  {
    std::ifstream      in(name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }


  const std::string mesh_and_time = R"(
set Dimension = 2
subsection Mesh
  set Subdivisions = 16
end
subsection Simulation
  set End time = 0.5
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Output
  set Progress = false
end
)";

  const std::string dust_body = R"(
  set Region = sphere
  set Center = 0.35, 0.5
  set Radius = 0.15
  set Density = 2
  set Initial velocity = 0.4 * (y - 0.5) + 0.1; 0.3 * (x - 0.35)
  set Material = stress free
  subsection Stress free
    set Signal speed = 2
  end
end
)";

  const std::string elastic_body = R"(
  set Region = box
  set Box lower corner = 0.7, 0.1
  set Box upper corner = 0.9, 0.3
  set Density = 1
  set Initial velocity = 0.5 * (x - 0.8); 0
  set Material = linear elastic
  subsection Linear elastic
    set Young's modulus = 40
    set Poisson's ratio = 0.25
  end
end
)";
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  bool listed = false;
  for (const auto &model : Material::Registry::entries())
    listed |= (model.name == "stress free");
  deallog << "'stress free' is a registered material model: " << yes_no(listed)
          << std::endl;

  {
    Simulator<2> simulator(
      Parameters::read_string(mesh_and_time + "subsection Body 0" + dust_body));
    const ParticleStore<2>   &particles = simulator.get_particles();
    const unsigned int        field = particles.field_index("volume_strain");
    std::vector<Tensor<1, 2>> initial_velocity(particles.size());
    std::vector<double>       initial_volume(particles.size());
    std::vector<unsigned int> initial_cell(particles.size());
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        initial_velocity[particles.id[p]] = particles.velocity[p];
        initial_volume[particles.id[p]]   = particles.volume[p];
        initial_cell[particles.id[p]]     = particles.cell[p];
      }
    // The fastest particle: c = 2 plus its speed.
    double fastest = 0;
    for (const Tensor<1, 2> &u : initial_velocity)
      fastest = std::max(fastest, 2 + u.norm());
    simulator.advance();
    const double h           = simulator.get_grid().minimum_cell_size();
    const double expected_dt = 0.5 * h / fastest;
    std::cout << "h " << h << std::endl;
    std::cout << "first step " << simulator.get_time_step() << " expected "
              << expected_dt << std::endl;
    deallog << "CFL step from the model's signal speed (1e-14): "
            << yes_no(std::abs(simulator.get_time_step() / expected_dt - 1) <
                      1e-14)
            << std::endl;
    while (!simulator.finished())
      simulator.advance();

    double       velocity_change = 0, field_error = 0, largest_strain = 0;
    unsigned int n_moved              = 0;
    const std::vector<double> &strain = particles.field<double>(field);
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const unsigned int id = particles.id[p];
        velocity_change =
          std::max(velocity_change,
                   (particles.velocity[p] - initial_velocity[id]).norm());
        const double exact = std::log(particles.volume[p] / initial_volume[id]);
        field_error        = std::max(field_error, std::abs(strain[p] - exact));
        largest_strain     = std::max(largest_strain, std::abs(exact));
        n_moved += (particles.cell[p] != initial_cell[id]);
      }
    std::cout << "steps " << simulator.get_step() << " velocity change "
              << velocity_change << " field error " << field_error
              << " largest volume strain " << largest_strain << " moved "
              << n_moved << " of " << particles.size() << std::endl;
    deallog << "particle velocities unchanged (exactly): "
            << yes_no(velocity_change == 0) << std::endl;
    deallog << "strain energy zero (exactly): "
            << yes_no(simulator.get_energies().strain == 0) << std::endl;
    deallog << "particles changed cells: " << yes_no(n_moved > 10) << std::endl;
    deallog << "volumes changed (> 1e-3): " << yes_no(largest_strain > 1e-3)
            << std::endl;
    deallog << "declared field = ln(v/v0) of its particle (1e-13): "
            << yes_no(field_error < 1e-13) << std::endl;
  }

  {
    // The elastic body alone, then with the dust body far from it.
    const std::string fixed_steps = R"(
subsection Simulation
  set Time step mode = fixed
  set Time step = 0.005
end
)";
    Simulator<2>      alone(Parameters::read_string(
      mesh_and_time + fixed_steps + "subsection Body 0" + elastic_body));
    Simulator<2>      both(Parameters::read_string(
      mesh_and_time + fixed_steps +
      "subsection Bodies\n  set Number of bodies = 2\nend\n"
           "subsection Body 0" +
      dust_body + "subsection Body 1" + elastic_body));
    const double      kinetic = alone.get_energies().kinetic;
    double            largest = 0, difference = 0;
    while (!alone.finished())
      {
        alone.advance();
        both.advance();
        const double u_alone = alone.get_energies().strain;
        largest              = std::max(largest, u_alone);
        difference =
          std::max(difference, std::abs(both.get_energies().strain - u_alone));
      }
    std::cout << "elastic body: initial K " << kinetic << " largest U "
              << largest << " largest difference with the dust body "
              << difference << std::endl;
    deallog << "elastic body stressed (largest U > K0 / 10): "
            << yes_no(largest > 0.1 * kinetic) << std::endl;
    deallog << "its strain energy unchanged by the dust body at every step "
               "(1e-14 of the largest): "
            << yes_no(difference <= 1e-14 * largest) << std::endl;
  }

  {
    Simulator<2> simulator(Parameters::read_string(
      mesh_and_time + "subsection Body 0" + dust_body + R"(
subsection Simulation
  set End time = 0.05
end
subsection Output
  set Directory = results-material-plugin
  set Overwrite = true
  set Write particle table = true
end
)"));
    simulator.run();
    const std::string vtu = read("results-material-plugin/particles-00001.vtu");
    const std::string table =
      read("results-material-plugin/particles-00001.csv");
    deallog << "particle VTU has the field volume_strain: "
            << yes_no(vtu.find("Name=\"volume_strain\"") != std::string::npos)
            << std::endl;
    const std::string header = table.substr(0, table.find('\n'));
    deallog << "particle table has the column volume_strain: "
            << yes_no(header.find(",volume_strain") != std::string::npos)
            << std::endl;
  }
}
