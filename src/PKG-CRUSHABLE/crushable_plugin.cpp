/* ----------------------------------------------------------------------
   crushable: registration of every crushable style with LAMMPS's plugin loader.
   The file name ends in "plugin.so" so that LAMMPS loads it from LAMMPS_PLUGIN_PATH at start-up.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "crushable_read_mesh.h"
#include "compute_crushable_crater.h"
#include "compute_crushable_energy.h"
#include "compute_crushable_fragments.h"
#include "compute_crushable_fragments_atom.h"
#include "fix_crushable_fragments_output.h"
#include "fix_crushable_tet.h"
#include "fix_crushable_vtk.h"
#include "pair_crushable_contact.h"
#include "pair_crushable_sph.h"

using namespace LAMMPS_NS;

namespace {

Command *read_mesh_creator(LAMMPS *lmp)
{
  return new CrushableReadMesh(lmp);
}

Fix *tet_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCrushableTet(lmp, argc, argv);
}

Fix *fragments_output_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCrushableFragmentsOutput(lmp, argc, argv);
}

Fix *vtk_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCrushableVtk(lmp, argc, argv);
}

Pair *contact_creator(LAMMPS *lmp)
{
  return new PairCrushableContact(lmp);
}

Pair *sph_creator(LAMMPS *lmp)
{
  return new PairCrushableSph(lmp);
}

Compute *energy_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCrushableEnergy(lmp, argc, argv);
}

Compute *fragments_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCrushableFragments(lmp, argc, argv);
}

Compute *crater_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCrushableCrater(lmp, argc, argv);
}

Compute *fragments_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCrushableFragmentsAtom(lmp, argc, argv);
}

void register_style(void *lmp, void *handle, lammpsplugin_regfunc reg, const char *style,
                    const char *name, const char *info, lammpsplugin_factory1 *creator)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "crushable developers";
  plugin.creator.v1 = creator;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  register_style(lmp, handle, reg, "command", "crushable/read_mesh",
                 "crushable: read a Gmsh 4.1 tetrahedral mesh", (lammpsplugin_factory1 *) &read_mesh_creator);
  lammpsplugin_t fix;
  fix.version = LAMMPS_VERSION;
  fix.style = "fix";
  fix.name = "crushable/tet";
  fix.info = "crushable: explicit 4-node tetrahedra on mesh atoms";
  fix.author = "crushable developers";
  fix.creator.v2 = (lammpsplugin_factory2 *) &tet_creator;
  fix.handle = handle;
  (*reg)(&fix, lmp);
  lammpsplugin_t compute = fix;
  compute.style = "compute";
  compute.name = "crushable/energy";
  compute.info = "crushable: energy balance of the crushable bodies";
  compute.creator.v2 = (lammpsplugin_factory2 *) &energy_creator;
  (*reg)(&compute, lmp);
  lammpsplugin_t fragments = compute;
  fragments.name = "crushable/fragments";
  fragments.info = "crushable: fragment cloud totals and distributions (energetic, statistical)";
  fragments.creator.v2 = (lammpsplugin_factory2 *) &fragments_creator;
  (*reg)(&fragments, lmp);
  lammpsplugin_t fragments_atom = compute;
  fragments_atom.name = "crushable/fragments/atom";
  fragments_atom.info = "crushable: fragments of each particle (energetic theory, eq. 32)";
  fragments_atom.creator.v2 = (lammpsplugin_factory2 *) &fragments_atom_creator;
  (*reg)(&fragments_atom, lmp);
  lammpsplugin_t crater = compute;
  crater.name = "crushable/crater";
  crater.info = "crushable: hole and crater diameters on a target face (Table 3)";
  crater.creator.v2 = (lammpsplugin_factory2 *) &crater_creator;
  (*reg)(&crater, lmp);
  lammpsplugin_t vtk = fix;
  vtk.name = "crushable/vtk";
  vtk.info = "crushable: ParaView output of the tetrahedral mesh";
  vtk.creator.v2 = (lammpsplugin_factory2 *) &vtk_creator;
  (*reg)(&vtk, lmp);
  lammpsplugin_t output = fix;
  output.name = "crushable/fragments/output";
  output.info = "crushable: fragment records (conversions, snapshots) to a CSV file";
  output.creator.v2 = (lammpsplugin_factory2 *) &fragments_output_creator;
  (*reg)(&output, lmp);
  register_style(lmp, handle, reg, "pair", "crushable/contact",
                 "crushable: frictionless pinball contact of bodies and particles",
                 (lammpsplugin_factory1 *) &contact_creator);
  register_style(lmp, handle, reg, "pair", "crushable/sph",
                 "crushable: eroded particles as smoothed particles of their material",
                 (lammpsplugin_factory1 *) &sph_creator);
}
