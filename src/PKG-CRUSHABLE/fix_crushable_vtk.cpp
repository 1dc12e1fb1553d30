/* ----------------------------------------------------------------------
   crushable: fix ID group crushable/vtk N prefix tet-fix-ID [every T] [final yes|no] [format binary|ascii]

   Every N steps, or each time the simulated time passes a multiple of T, and at the start and the
   end of each run, writes prefix_STEP.vtu, the group's nodes and the elements whose four nodes are
   in the group, with the node velocities and the element fields of fix crushable/tet tet-fix-ID,
   and rewrites prefix.pvd, the time series ParaView opens. The data of all ranks is gathered on
   rank 0, which writes (zlib-compressed binary by default, as ParaView's own writers do).
------------------------------------------------------------------------- */

#include "fix_crushable_vtk.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "core/input_error.h"
#include "core/vtu_writer.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "platform.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int kNodeValues = 7;                 // tag, x, y, z, vx, vy, vz
constexpr int kTetColumns = 16;                // fix crushable/tet's columns before its output/state ones
const char *kScalarNames[] = {"pressure", "damage", "porosity", "temperature", "plastic_strain",
                              "fragment_size", "density", "failed"};

// All ranks' values on rank 0.
std::vector<double> gather(const std::vector<double> &mine, MPI_Comm world, int me, int nprocs)
{
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (me == 0) {
    for (int p = 1; p < nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
    all.resize(offsets[nprocs - 1] + counts[nprocs - 1]);
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, world);
  return all;
}

}    // namespace

FixCrushableVtk::FixCrushableVtk(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tet(nullptr), tet_state(nullptr), nodes_index(-1), last_written(-1)
{
  if (narg < 6)
    error->all(FLERR, "fix crushable/vtk needs: N prefix tet-fix-ID [every T] [final yes|no] [format binary|ascii]");
  const int every_steps = utils::inumeric(FLERR, arg[3], false, lmp);
  if (every_steps < 0) error->all(FLERR, 3, "fix crushable/vtk N must be >= 0 (0: with every T), got {}", every_steps);
  if (every_steps > 0) schedule = crushable::OutputSchedule::every_steps(every_steps);
  prefix = arg[4];
  tet_id = arg[5];
  for (int iarg = 6; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/vtk " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "every") {
      const double interval = utils::numeric(FLERR, value, false, lmp);
      if (!(interval > 0.0))
        error->all(FLERR, iarg + 1, "fix crushable/vtk: every T needs a simulated time T > 0 s, got {}", interval);
      if (every_steps > 0)
        error->all(FLERR, iarg, "fix crushable/vtk: frames every {} steps or every {} s, not both; give N = 0 "
                                "with every T", every_steps, interval);
      schedule = crushable::OutputSchedule::every_time(interval);
    } else if (key == "final") {
      final_frame = utils::logical(FLERR, value, false, lmp) != 0;
    } else if (key == "format" && (value == "binary" || value == "ascii")) {
      encoding = value == "binary" ? crushable::VtuEncoding::binary : crushable::VtuEncoding::ascii;
    } else {
      error->all(FLERR, iarg, "fix crushable/vtk: unknown keyword '{} {}'; expected every T, final yes|no or "
                              "format binary|ascii", key, value);
    }
  }
  if (!schedule.periodic())
    error->all(FLERR, 3, "fix crushable/vtk: N = 0 needs 'every T' (frames by simulated time)");
  // the folder of the frames: made here, so that a path that cannot be written fails at this command
  const std::string folder = platform::path_dirname(prefix);
  int made = 1;
  if (comm->me == 0 && folder != "." && !platform::path_is_directory(folder))
    made = platform::mkdir(folder) == 0 && platform::path_is_directory(folder);
  MPI_Bcast(&made, 1, MPI_INT, 0, world);
  if (!made)
    error->all(FLERR, 4, "fix crushable/vtk: cannot create the folder {} of the prefix {}: {}", folder, prefix,
               utils::getsyserror());
}

int FixCrushableVtk::setmask()
{
  return END_OF_STEP;
}

void FixCrushableVtk::init()
{
  Fix *fix = modify->get_fix_by_id(tet_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "fix crushable/vtk: {} is not the ID of a fix crushable/tet", tet_id);
  tet = fix;
  tet_state = dynamic_cast<CrushableElements *>(fix);
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  if (!conn.found()) error->all(FLERR, "fix crushable/vtk: no mesh; use crushable/read_mesh first");
  nodes_index = conn.nodes;
}

void FixCrushableVtk::setup(int)
{
  schedule.start(simulated_time());
  write_frame();
}

void FixCrushableVtk::end_of_step()
{
  if (schedule.due(update->ntimestep, simulated_time())) write_frame();
}

void FixCrushableVtk::post_run()
{
  if (final_frame) write_frame();    // once: a frame of this step is not written twice
}

double FixCrushableVtk::simulated_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

// Node with ID tag in this fix's group, from its local or ghost copy (LAMMPS communicates the
// masks of ghosts); false if it is not known on this rank.
bool FixCrushableVtk::node_in_group(tagint tag) const
{
  const int m = atom->map(tag);
  return m >= 0 && (atom->mask[m] & groupbit);
}

void FixCrushableVtk::write_frame()
{
  if (update->ntimestep == last_written) return;
  last_written = update->ntimestep;
  const int nodes_bit = group->bitmask[group->find(CrushableMesh::kNodesGroup)];
  const int elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  std::vector<double> nodes, elements;
  double **x = atom->x, **v = atom->v;
  double **fields = tet->array_atom;
  const int nfields = tet->size_peratom_cols, nvalues = 4 + nfields;
  for (int i = 0; i < atom->nlocal; ++i) {
    if ((atom->mask[i] & nodes_bit) && (atom->mask[i] & groupbit)) {
      nodes.insert(nodes.end(), {static_cast<double>(atom->tag[i]), x[i][0], x[i][1], x[i][2], v[i][0],
                                 v[i][1], v[i][2]});
    } else if ((atom->mask[i] & elements_bit) && fields[i][14] > 0.0) {
      const int *tags = atom->iarray[nodes_index][i];
      if (!(node_in_group(tags[0]) && node_in_group(tags[1]) && node_in_group(tags[2]) && node_in_group(tags[3])))
        continue;
      for (int k = 0; k < 4; ++k) elements.push_back(tags[k]);
      elements.insert(elements.end(), fields[i], fields[i] + nfields);
    }
  }
  const auto all_nodes = gather(nodes, world, comm->me, comm->nprocs);
  const auto all_elements = gather(elements, world, comm->me, comm->nprocs);
  std::string failure;
  if (comm->me == 0) {
    try {
      crushable::VtuMesh mesh;
      const std::size_t nn = all_nodes.size() / kNodeValues, ne = all_elements.size() / nvalues;
      // points ordered by tag, so that element node tags find their point index by bisection
      std::vector<std::pair<double, std::size_t>> order(nn);
      for (std::size_t k = 0; k < nn; ++k) order[k] = {all_nodes[kNodeValues * k], k};
      std::sort(order.begin(), order.end());
      crushable::VtuField velocity{"velocity", 3, {}};
      for (const auto &[tag, k] : order) {
        mesh.points.insert(mesh.points.end(), &all_nodes[kNodeValues * k + 1], &all_nodes[kNodeValues * k + 4]);
        velocity.values.insert(velocity.values.end(), &all_nodes[kNodeValues * k + 4], &all_nodes[kNodeValues * k + 7]);
      }
      mesh.point_fields.push_back(std::move(velocity));
      std::vector<crushable::VtuField> scalars;
      for (const char *name : kScalarNames) scalars.push_back({name, 1, {}});
      crushable::VtuField stress{"stress", 9, {}};
      crushable::VtuField crack_damage{"crack_damage", 1, {}};    // column 16
      // output/state columns, named after their variable (crack_normal_1[2] -> crack_normal_1_2)
      std::vector<crushable::VtuField> state_fields;
      for (std::string name : tet_state->state_output_names()) {
        std::replace(name.begin(), name.end(), '[', '_');
        name.erase(std::remove(name.begin(), name.end(), ']'), name.end());
        state_fields.push_back({name, 1, {}});
      }
      for (std::size_t e = 0; e < ne; ++e) {
        const double *r = &all_elements[nvalues * e];
        std::array<long, 4> tet_points;
        for (int k = 0; k < 4; ++k) {
          const auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(r[k], std::size_t(0)));
          if (it == order.end() || it->first != r[k])
            throw crushable::InputError("node " + std::to_string(static_cast<long>(r[k])) + " of an element is missing");
          tet_points[k] = static_cast<long>(it - order.begin());
        }
        mesh.tets.push_back(tet_points);
        const double *f = r + 4;
        for (int s = 0; s < 8; ++s) scalars[s].values.push_back(f[s]);
        // columns 9-14: xx yy zz xy xz yz
        stress.values.insert(stress.values.end(), {f[8], f[11], f[12], f[11], f[9], f[13], f[12], f[13], f[10]});
        crack_damage.values.push_back(f[15]);
        for (std::size_t k = 0; k < state_fields.size(); ++k) state_fields[k].values.push_back(f[kTetColumns + k]);
      }
      for (auto &s : scalars) mesh.cell_fields.push_back(std::move(s));
      mesh.cell_fields.push_back(std::move(stress));
      mesh.cell_fields.push_back(std::move(crack_damage));
      for (auto &f : state_fields) mesh.cell_fields.push_back(std::move(f));
      const std::string file = fmt::format("{}_{}.vtu", prefix, update->ntimestep);
      crushable::write_vtu(file, mesh, encoding);
      const auto slash = file.find_last_of('/');
      frames.emplace_back(simulated_time(), slash == std::string::npos ? file : file.substr(slash + 1));
      crushable::write_pvd(prefix + ".pvd", frames);
    } catch (const crushable::InputError &e) {
      failure = e.what();
    }
  }
  // every rank stops with rank 0's message
  int len = static_cast<int>(failure.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  if (len > 0) {
    failure.resize(len);
    MPI_Bcast(failure.data(), len, MPI_CHAR, 0, world);
    error->all(FLERR, "fix crushable/vtk: {}", failure);
  }
}
