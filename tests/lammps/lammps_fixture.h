// A LAMMPS instance in-process with the crushable plugin loaded, as LAMMPS's own unittest/ does.
#pragma once

#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <functional>
#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

// A quiet LAMMPS instance on comm with the crushable plugin loaded. LAMMPS keeps one global plugin
// list: only one instance at a time may hold the plugin.
inline LAMMPS_NS::LAMMPS *new_crushable_lammps(MPI_Comm comm)
{
  LAMMPS_NS::LAMMPS::argv args = {"crushable_test", "-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
  auto *l = new LAMMPS_NS::LAMMPS(args, comm);
  l->input->one("plugin load " CRUSHABLE_PLUGIN_FILE);
  return l;
}

// The same run on rank 0 alone (MPI_COMM_SELF), its results sent to every rank, and on all ranks:
// {serial, all}. run(comm) returns n numbers.
template <typename Run> std::pair<std::vector<double>, std::vector<double>> serial_and_all(Run run, int n)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  std::vector<double> serial(n, 0.0);
  if (me == 0) serial = run(MPI_COMM_SELF);
  MPI_Bcast(serial.data(), n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return {serial, run(MPI_COMM_WORLD)};
}

class CrushableLammpsTest : public ::testing::Test {
 protected:
  LAMMPS_NS::LAMMPS *lmp = nullptr;

  void SetUp() override { lmp = new_crushable_lammps(MPI_COMM_WORLD); }

  void TearDown() override
  {
    delete lmp;
    lmp = nullptr;
  }

  void command(const std::string &line) { lmp->input->one(line); }

  double equal_variable(const std::string &expression)
  {
    command("variable crushable_test_tmp equal " + expression);
    return lmp->input->variable->compute_equal("v_crushable_test_tmp");
  }

  // Run `line`, which must fail with a LAMMPS error whose message matches `pattern`.
  void expect_error(const std::string &line, const std::string &pattern)
  {
    try {
      command(line);
    } catch (LAMMPS_NS::LAMMPSException &e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex(pattern)) << "command: " << line;
      return;
    }
    ADD_FAILURE() << "no error from: " << line;
  }

  int nprocs() const
  {
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
};
