#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# An example Slurm batch script for a run across nodes (edit the resources and the case; submit with
# `sbatch scripts/slurm_run.sh CASE.yaml OUT_DIR`). One rank per socket or node with OpenMP threads
# for its cores is the layout the slabs suit (a rank's halo is two thin planes of particles; its
# pair loop scales over threads within it). `build/hemosph check CASE.yaml --ranks N` prints the
# particles and halo per rank before you ask for nodes. Rank 0 writes checkpoint.h5 (the whole
# state) every output.checkpoint_wall_time: a job that hits its time limit continues with
# `--restart OUT_DIR/checkpoint.h5` in the next job, on any number of ranks.
#SBATCH --job-name=hemosph
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=2
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --output=hemosph-%j.log
set -euo pipefail
case_file="${1:?usage: sbatch scripts/slurm_run.sh CASE.yaml OUT_DIR}"
out_dir="${2:?usage: sbatch scripts/slurm_run.sh CASE.yaml OUT_DIR}"
export OMP_NUM_THREADS="${SLURM_CPUS_PER_TASK:-1}"
export OMP_PROC_BIND=close OMP_PLACES=cores
# srun starts the ranks through Slurm's PMI; with Open MPI's own launcher use
# `mpirun --map-by socket:PE=$OMP_NUM_THREADS build/hemosph run ...` instead.
if [ -f "$out_dir/checkpoint.h5" ]; then
  srun --cpu-bind=cores build/hemosph run "$case_file" --restart "$out_dir/checkpoint.h5"
else
  srun --cpu-bind=cores build/hemosph run "$case_file" --out "$out_dir"
fi
