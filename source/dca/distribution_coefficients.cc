#include <dcmpm/dca/distribution_coefficients.h>

#include <algorithm>
#include <cmath>

namespace dcmpm
{
  void
  DistributionCoefficients::compute(const std::vector<double>       &node_mass,
                                    const std::vector<char>         &touched,
                                    const std::vector<unsigned int> &offsets,
                                    const std::vector<unsigned int> &indices,
                                    const SmallNodeTest             &test,
                                    const bool                       enabled,
                                    const unsigned int n_classified)
  {
    const unsigned int n_nodes =
      std::min<unsigned int>(node_mass.size(), n_classified);
    small_nodes.clear();
    treated_nodes.clear();
    small_flag.assign(node_mass.size(), false);
    ratio.assign(node_mass.size(), 1.0);
    smallest_ratio = 1.0;
    row_offsets.assign(1, 0);
    row_nodes.clear();
    row_values.clear();

    for (unsigned int l = 0; l < n_nodes; ++l)
      {
        if (!touched[l])
          continue;
        double largest = node_mass[l];
        for (unsigned int k = offsets[l]; k < offsets[l + 1]; ++k)
          largest = std::max(largest, node_mass[indices[k]]);
        // A node without mass next to nodes without mass is outside the
        // material: nothing to do there.
        if (!(largest > 0))
          continue;
        ratio[l] = node_mass[l] / largest;
        if (node_mass[l] > 0)
          smallest_ratio = std::min(smallest_ratio, ratio[l]);
        if (!test.is_small(l, node_mass[l], largest))
          continue;

        // A massless node next to the material is small too.
        // Its force is zero unless a particle sits exactly on the far face
        // of its cell (S_l = 0 but grad S_l != 0); giving it a row moves
        // that force instead of losing it, so momentum stays exact. It is
        // not counted or flagged as small: nothing about it is "small".
        if (node_mass[l] > 0)
          {
            small_nodes.push_back(l);
            small_flag[l] = true;
          }
        if (!enabled)
          continue;
        treated_nodes.push_back(l);

        // Eq. (41): C_li proportional to sqrt(m_i) over {l} U N(l); the row
        // from the sparsity pattern already contains l itself.
        double sum = 0;
        for (unsigned int k = offsets[l]; k < offsets[l + 1]; ++k)
          sum += std::sqrt(node_mass[indices[k]]);
        for (unsigned int k = offsets[l]; k < offsets[l + 1]; ++k)
          {
            const unsigned int i = indices[k];
            if (node_mass[i] > 0)
              {
                row_nodes.push_back(i);
                row_values.push_back(std::sqrt(node_mass[i]) / sum);
              }
          }
        row_offsets.push_back(row_nodes.size());
      }
  }



  void
  DistributionCoefficients::set_ghost_ratios(
    const std::vector<double> &node_mass,
    const SmallNodeTest       &test,
    const unsigned int         n_classified)
  {
    for (unsigned int l = n_classified; l < node_mass.size(); ++l)
      small_flag[l] = (node_mass[l] > 0 &&
                       (test.step_ratio != nullptr ? (*test.step_ratio)[l] > 1 :
                                                     ratio[l] < test.alpha));
  }



  template <typename Value>
  void
  DistributionCoefficients::distribute_forces(std::vector<Value> &force) const
  {
    if (treated_nodes.empty())
      return;
    // f_new = f + sum over treated l of (C_l. - e_l) f_l, with the f_l taken
    // before any of them is moved.
    std::vector<Value> moved(treated_nodes.size());
    for (unsigned int k = 0; k < treated_nodes.size(); ++k)
      {
        moved[k]                = force[treated_nodes[k]];
        force[treated_nodes[k]] = 0;
      }
    for (unsigned int k = 0; k < treated_nodes.size(); ++k)
      for (unsigned int e = row_offsets[k]; e < row_offsets[k + 1]; ++e)
        force[row_nodes[e]] += row_values[e] * moved[k];
  }



  template <typename Value>
  void
  DistributionCoefficients::weight_velocities(
    const std::vector<Value> &velocity,
    std::vector<Value>       &weighted) const
  {
    weighted = velocity;
    for (unsigned int k = 0; k < treated_nodes.size(); ++k)
      {
        Value sum = Value();
        for (unsigned int e = row_offsets[k]; e < row_offsets[k + 1]; ++e)
          sum += row_values[e] * velocity[row_nodes[e]];
        weighted[treated_nodes[k]] = sum;
      }
  }



  double
  DistributionCoefficients::coefficient(const unsigned int l,
                                        const unsigned int i) const
  {
    const auto row =
      std::lower_bound(treated_nodes.begin(), treated_nodes.end(), l);
    if (row != treated_nodes.end() && *row == l)
      {
        const unsigned int k = row - treated_nodes.begin();
        for (unsigned int e = row_offsets[k]; e < row_offsets[k + 1]; ++e)
          if (row_nodes[e] == i)
            return row_values[e];
        return 0.0;
      }
    return (l == i ? 1.0 : 0.0);
  }



  // Tensors for the forces and velocities, double for heat flows and
  // temperatures.
  template void
  DistributionCoefficients::distribute_forces(
    std::vector<Tensor<1, 1>> &) const;
  template void
  DistributionCoefficients::distribute_forces(
    std::vector<Tensor<1, 2>> &) const;
  template void
  DistributionCoefficients::distribute_forces(
    std::vector<Tensor<1, 3>> &) const;
  template void
  DistributionCoefficients::distribute_forces(std::vector<double> &) const;
  template void
  DistributionCoefficients::weight_velocities(
    const std::vector<Tensor<1, 1>> &,
    std::vector<Tensor<1, 1>> &) const;
  template void
  DistributionCoefficients::weight_velocities(
    const std::vector<Tensor<1, 2>> &,
    std::vector<Tensor<1, 2>> &) const;
  template void
  DistributionCoefficients::weight_velocities(
    const std::vector<Tensor<1, 3>> &,
    std::vector<Tensor<1, 3>> &) const;
  template void
  DistributionCoefficients::weight_velocities(const std::vector<double> &,
                                              std::vector<double> &) const;
} // namespace dcmpm
