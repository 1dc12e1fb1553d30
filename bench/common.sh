# Sourced by the bench/*/run.sh scripts, after they set $here to their own directory:
# bench_setup NAME [BUILD] sets $build (BUILD, default build/ at the top of the repository),
# creates the work directory $build/bench-NAME and changes into it, and sets $mpi_root (mpirun's
# flag when run as root) and $python (Debian's python3, which has numpy and matplotlib).
bench_setup() {
  build=$(cd "${2:-$here/../../build}" && pwd)
  work="$build/bench-$1"
  mkdir -p "$work"
  cd "$work"
  mpi_root=""
  [ "$(id -u)" = 0 ] && mpi_root="--allow-run-as-root"
  python=python3
  [ -x /usr/bin/python3 ] && python=/usr/bin/python3
  return 0
}

# yardstick: LAMMPS's own examples/peri/in.peri.pmb on one rank, run in its directory of the
# pinned source tree, as the measure of this machine's speed in the same minutes (it varies by up
# to 40%). Prints "SECONDS PARTICLE_STEPS_PER_SECOND" (wall time of the run, and the particle-steps
# per second of its loop); a figure of a benchmark is comparable with another run's only as a
# ratio to the yardstick of its own run.
yardstick() {
  local source log t0 t1
  source=$("$here/../../scripts/fetch_lammps.sh" | tail -1)
  log="$work/log.yardstick"
  t0=$(date +%s.%N)
  (cd "$source/examples/peri" && OMP_NUM_THREADS=1 "$build/bin/lmp" -in in.peri.pmb -log "$log" -screen none)
  t1=$(date +%s.%N)
  "$python" - "$log" "$t0" "$t1" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
loop, steps, atoms = re.findall(r"Loop time of ([0-9.e+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)[-1]
print(f"{float(sys.argv[3]) - float(sys.argv[2]):.1f} {int(atoms) * int(steps) / float(loop):.4g}")
PY
}
