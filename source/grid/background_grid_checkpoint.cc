#include <dcmpm/base/exceptions.h>
#include <dcmpm/grid/background_grid.h>

#include <deal.II/grid/grid_tools.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>

#include "background_grid_objects.h"

// BackgroundGrid's moving of cell data: each cell's vertices and the bytes
// its owner packs (particles, node states) through p4est's repartition,
// and the checkpoint's mesh: p4est's save and load on several processes,
// one record per cell on a serial mesh (read on any number of processes).

namespace dcmpm
{
  template <int dim>
  std::vector<char>
  BackgroundGrid<dim>::pack_cell(
    const unsigned int                                          c,
    const std::function<std::vector<char>(const unsigned int)> &pack) const
  {
    // The vertices first: they cannot be rebuilt on another partition (the
    // Transformation acts on the refined mesh, and distort_random draws its
    // shifts by vertex number, which depends on the partition), so the
    // geometry travels with the cell.
    std::vector<char> bytes(sizeof(vertices[c]));
    std::memcpy(bytes.data(), vertices[c].data(), sizeof(vertices[c]));
    const std::vector<char> data = pack(c);
    bytes.insert(bytes.end(), data.begin(), data.end());
    return bytes;
  }



  template <int dim>
  void
  BackgroundGrid<dim>::unpack_cell(
    const unsigned int c,
    const char        *begin,
    const char        *end,
    std::vector<bool> &moved,
    const std::function<void(const unsigned int, const std::vector<char> &)>
      &unpack)
  {
    std::array<Point<dim>, nodes_per_cell> saved;
    Assert(end - begin >= static_cast<std::ptrdiff_t>(sizeof(saved)),
           ExcInternalError());
    std::memcpy(saved.data(), begin, sizeof(saved));
    const auto &cell = deal->cells[c];
    for (unsigned int v = 0; v < nodes_per_cell; ++v)
      {
        cell->vertex(v)              = saved[v];
        moved[cell->vertex_index(v)] = true;
      }
    unpack(c, std::vector<char>(begin + sizeof(saved), end));
  }



  template <int dim>
  void
  BackgroundGrid<dim>::finish_vertex_moves(std::vector<bool> &moved)
  {
    if constexpr (dim > 1)
      if (const auto tria = deal->distributed())
        {
          // Ghost cells get their vertices from the owners.
          const std::vector<bool> owned = GridTools::get_locally_owned_vertices(
            static_cast<const Triangulation<dim> &>(*tria));
          for (unsigned int v = 0; v < moved.size(); ++v)
            moved[v] = moved[v] && owned[v];
          tria->communicate_locally_moved_vertices(moved);
        }
    (void)moved;
    // The cache's search trees hold vertex positions.
    deal->cache = std::make_unique<GridTools::Cache<dim>>(*deal->triangulation,
                                                          deal->mapping);
    cache_cell_data();
  }



  template <int dim>
  void
  BackgroundGrid<dim>::repartition(
    const std::function<unsigned int(const unsigned int)>      &weight,
    const std::function<std::vector<char>(const unsigned int)> &pack,
    const std::function<void(const unsigned int, const std::vector<char> &)>
      &unpack)
  {
    (void)weight;
    (void)pack;
    (void)unpack;
    // A serial mesh (one process) has nothing to balance.
    if constexpr (dim > 1)
      if (const auto tria = deal->distributed())
        {
          using cell_iterator   = typename Triangulation<dim>::cell_iterator;
          const auto connection = tria->signals.weight.connect(
            [&weight](const cell_iterator &cell,
                      const typename Triangulation<dim>::CellStatus) {
              return weight(cell->active_cell_index());
            });
          const unsigned int handle = tria->register_data_attach(
            [&](const cell_iterator &cell,
                const typename Triangulation<dim>::CellStatus) {
              return pack_cell(cell->active_cell_index(), pack);
            },
            /*returns_variable_size_data=*/true);
          tria->repartition();
          connection.disconnect();

          deal->dof_handler->distribute_dofs(deal->fe);
          cache_cell_data();
          unpack_attached_data(handle, unpack);
        }
  }



  template <int dim>
  void
  BackgroundGrid<dim>::unpack_attached_data(
    const unsigned int handle,
    const std::function<void(const unsigned int, const std::vector<char> &)>
      &unpack)
  {
    (void)handle;
    (void)unpack;
    if constexpr (dim > 1)
      {
        const auto tria = deal->distributed();
        Assert(tria != nullptr, ExcInternalError());
        using cell_iterator = typename Triangulation<dim>::cell_iterator;
        std::vector<bool> moved(tria->n_vertices(), false);
        tria->notify_ready_to_unpack(
          handle,
          [&](const cell_iterator &cell,
              const typename Triangulation<dim>::CellStatus,
              const boost::iterator_range<std::vector<char>::const_iterator>
                &data) {
            unpack_cell(cell->active_cell_index(),
                        &*data.begin(),
                        &*data.begin() + data.size(),
                        moved,
                        unpack);
          });
        finish_vertex_moves(moved);
      }
  }



  template <int dim>
  void
  BackgroundGrid<dim>::save(
    const std::string                                          &filename,
    const std::function<std::vector<char>(const unsigned int)> &pack) const
  {
    if constexpr (dim > 1)
      if (const auto tria = deal->distributed())
        {
          using cell_iterator = typename Triangulation<dim>::cell_iterator;
          tria->register_data_attach(
            [&](const cell_iterator &cell,
                const typename Triangulation<dim>::CellStatus) {
              return pack_cell(cell->active_cell_index(), pack);
            },
            /*returns_variable_size_data=*/true);
          tria->save(filename);
          return;
        }
    // A serial mesh: one record (length, bytes) per cell, in the order of
    // the active cell index, which the same parameters reproduce (and
    // which load() maps to the cells of p4est's mesh by their CellId).
    std::ofstream out(filename, std::ios::binary);
    for (unsigned int c = 0; c < n_cells(); ++c)
      {
        const std::vector<char> bytes  = pack_cell(c, pack);
        const std::uint64_t     length = bytes.size();
        out.write(reinterpret_cast<const char *>(&length), sizeof(length));
        out.write(bytes.data(), bytes.size());
      }
    out.close();
    DCMPM_CHECK_INPUT(!out.fail(), "Cannot write <" << filename << ">.");
  }



  template <int dim>
  void
  BackgroundGrid<dim>::load(
    const std::string &filename,
    const std::function<void(const unsigned int, const std::vector<char> &)>
      &unpack)
  {
    // p4est's save writes FILE.info next to FILE; the serial one does not.
    const bool p4est_file = std::ifstream(filename + ".info").good();
    if (!p4est_file)
      {
        load_cell_records(filename, unpack);
        return;
      }
    if constexpr (dim == 1)
      {
        DCMPM_CHECK_INPUT(false,
                          "The checkpoint mesh <"
                            << filename
                            << "> is p4est's, which has no 1D meshes: it is "
                               "not of this run.");
      }
    else
      {
        const types::global_cell_index n_saved_cells =
          deal->triangulation->n_global_active_cells();
        // p4est's load starts from the coarse mesh (the refinements of the
        // box come from the file); nothing may hold on to the refined one.
        // A run that was saved on several processes goes on with p4est's
        // mesh even where it is resumed on one.
        deal->make_triangulation(/*p4est=*/true);
        const auto tria = deal->distributed();
        create_coarse_mesh(*tria);
        try
          {
            tria->load(filename);
          }
        catch (const ExceptionBase &exc)
          {
            throw InputError("Cannot load the checkpoint mesh <" + filename +
                             ">: " + one_line_message(exc));
          }
        DCMPM_CHECK_INPUT(tria->n_global_active_cells() == n_saved_cells,
                          "The checkpoint mesh <"
                            << filename << "> has "
                            << tria->n_global_active_cells()
                            << " cells, the parameters give " << n_saved_cells
                            << ": it was written for another mesh.");
        deal->dof_handler = std::make_unique<DoFHandler<dim>>(*tria);
        deal->dof_handler->distribute_dofs(deal->fe);
        deal->cache =
          std::make_unique<GridTools::Cache<dim>>(*tria, deal->mapping);
        cache_cell_data();
        // After load(), the data saved with the mesh is unpacked through a
        // newly registered attachment (as SolutionTransfer::deserialize does).
        using cell_iterator       = typename Triangulation<dim>::cell_iterator;
        const unsigned int handle = tria->register_data_attach(
          [](const cell_iterator &,
             const typename Triangulation<dim>::CellStatus) {
            return std::vector<char>();
          },
          /*returns_variable_size_data=*/true);
        unpack_attached_data(handle, unpack);
      }
  }



  template <int dim>
  void
  BackgroundGrid<dim>::load_cell_records(
    const std::string &filename,
    const std::function<void(const unsigned int, const std::vector<char> &)>
      &unpack)
  {
    // Record k is the k-th active cell of the serial mesh of the
    // parameters. On a serial mesh that is cell k; on p4est's mesh (a serial
    // run resumed on several processes) the record goes to the locally
    // owned cell with the same place in the mesh, found on a serial copy of
    // the mesh (built from the parameters; its vertices do not matter). A
    // place is the CellId with the coarse cell's index for its coarse id:
    // p4est's coarse ids are its tree numbers, a serial mesh's are the
    // indices, and both number the coarse cells alike.
    std::vector<unsigned int> cell_of_record;
    if (deal->distributed() != nullptr)
      {
        const auto place = [](const Triangulation<dim> &tria) {
          std::map<types::coarse_cell_id, unsigned int> coarse_index;
          for (const auto &cell : tria.cell_iterators_on_level(0))
            coarse_index[cell->id().get_coarse_cell_id()] = cell->index();
          return [coarse_index](const CellId &id) {
            const ArrayView<const std::uint8_t> children =
              id.get_child_indices();
            return CellId(coarse_index.at(id.get_coarse_cell_id()),
                          std::vector<std::uint8_t>(children.begin(),
                                                    children.end()));
          };
        };
        Triangulation<dim> serial;
        serial.refine_global(create_coarse_mesh(serial) +
                             mesh_parameters.global_refinements);
        const auto                     place_here = place(*deal->triangulation);
        const auto                     place_serial = place(serial);
        std::map<CellId, unsigned int> owned;
        for (unsigned int c = 0; c < n_cells(); ++c)
          if (deal->cells[c]->is_locally_owned())
            owned.emplace(place_here(deal->cells[c]->id()), c);
        cell_of_record.assign(serial.n_active_cells(),
                              numbers::invalid_unsigned_int);
        for (const auto &cell : serial.active_cell_iterators())
          {
            const auto found = owned.find(place_serial(cell->id()));
            if (found != owned.end())
              cell_of_record[cell->active_cell_index()] = found->second;
          }
      }
    else
      {
        cell_of_record.resize(n_cells());
        std::iota(cell_of_record.begin(), cell_of_record.end(), 0U);
      }

    std::ifstream     in(filename, std::ios::binary);
    std::vector<bool> moved(deal->triangulation->n_vertices(), false);
    std::vector<char> bytes;
    for (const unsigned int c : cell_of_record)
      {
        std::uint64_t length = 0;
        in.read(reinterpret_cast<char *>(&length), sizeof(length));
        bytes.resize(in ? length : 0);
        in.read(bytes.data(), bytes.size());
        DCMPM_CHECK_INPUT(in.good() && length >= sizeof(vertices[0]),
                          "The checkpoint file <"
                            << filename << "> ends early: it was written "
                            << "for another mesh.");
        if (c != numbers::invalid_unsigned_int)
          unpack_cell(c, bytes.data(), bytes.data() + length, moved, unpack);
      }
    DCMPM_CHECK_INPUT(in.peek() == std::ifstream::traits_type::eof(),
                      "The checkpoint file <"
                        << filename
                        << "> holds more cells than the mesh: it was "
                           "written for another mesh.");
    finish_vertex_moves(moved);
  }



#define DCMPM_INSTANTIATE(dim)                                                 \
  template std::vector<char> BackgroundGrid<dim>::pack_cell(                   \
    const unsigned int,                                                        \
    const std::function<std::vector<char>(const unsigned int)> &) const;       \
  template void BackgroundGrid<dim>::unpack_cell(                              \
    const unsigned int,                                                        \
    const char *,                                                              \
    const char *,                                                              \
    std::vector<bool> &,                                                       \
    const std::function<void(const unsigned int, const std::vector<char> &)>   \
      &);                                                                      \
  template void BackgroundGrid<dim>::finish_vertex_moves(std::vector<bool> &); \
  template void BackgroundGrid<dim>::repartition(                              \
    const std::function<unsigned int(const unsigned int)> &,                   \
    const std::function<std::vector<char>(const unsigned int)> &,              \
    const std::function<void(const unsigned int, const std::vector<char> &)>   \
      &);                                                                      \
  template void BackgroundGrid<dim>::unpack_attached_data(                     \
    const unsigned int,                                                        \
    const std::function<void(const unsigned int, const std::vector<char> &)>   \
      &);                                                                      \
  template void BackgroundGrid<dim>::save(                                     \
    const std::string &,                                                       \
    const std::function<std::vector<char>(const unsigned int)> &) const;       \
  template void BackgroundGrid<dim>::load(                                     \
    const std::string &,                                                       \
    const std::function<void(const unsigned int, const std::vector<char> &)>   \
      &);                                                                      \
  template void BackgroundGrid<dim>::load_cell_records(                        \
    const std::string &,                                                       \
    const std::function<void(const unsigned int, const std::vector<char> &)>   \
      &);
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
