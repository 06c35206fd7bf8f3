#!/usr/bin/env bash
# svogi bench's matrix as a Slurm job array: array task K runs cell K (`svogi bench matrix
# --cell K`) and writes OUT/cell_KKKK.json, which names its host and its job
# ("host": {"name", "job"}). When every task is done, one `svogi bench summarize --out OUT`
# writes summary.md and summary.csv over them; it refuses records of another commit, other
# matrix settings or another device (bench/README.md, "Sweeps on many machines").
#
# Usage (from the project's root, OUT on a file system every node sees; the same MATRIX-OPTIONS
# for the listing and the jobs, since they number the cells; RUN-OPTIONS such as --warmup and
# --repeats go to the jobs only):
#   n=$(build/release/tools/svogi bench list-cells MATRIX-OPTIONS | wc -l)
#   sbatch --array=0-$((n - 1)) bench/slurm_matrix.sh OUT MATRIX-OPTIONS [RUN-OPTIONS]
#   build/release/tools/svogi bench summarize --out OUT      # after the array
# SVOGI names the svogi program (default build/release/tools/svogi). Each job opens its own
# headless EGL context on the GPU Slurm gave it (--gres=gpu:1; with its device cgroup that
# is the only one the job sees). --save-images is not for arrays: every job would write the
# same Mitsuba scenes.
#
#SBATCH --job-name=svogi-bench
#SBATCH --gres=gpu:1
#SBATCH --cpus-per-task=4
#SBATCH --time=00:30:00
#SBATCH --output=svogi-bench-%A_%a.out
set -euo pipefail

if [ $# -lt 1 ]; then
    echo "usage: sbatch --array=0-N bench/slurm_matrix.sh OUT [MATRIX-OPTIONS] [RUN-OPTIONS]" >&2
    exit 2
fi
out=$1
shift
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
    echo "slurm_matrix.sh: SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array" >&2
    exit 2
fi
svogi=${SVOGI:-build/release/tools/svogi}
exec "$svogi" bench matrix "$@" --cell "$SLURM_ARRAY_TASK_ID" --out "$out"
