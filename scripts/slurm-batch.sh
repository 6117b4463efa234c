#!/usr/bin/env bash
# A Slurm job array over a folder of meshes: array task i remeshes the i-th mesh of IN_DIR (sorted by name) with quadmesh remesh.
#
#   n=$(ls in/*.obj in/*.off in/*.ply in/*.stl 2>/dev/null | wc -l)
#   sbatch --array=0-$((n - 1)) scripts/slurm-batch.sh in out [remesh options, e.g. --delta 3%]
#
# Each task writes OUT_DIR/NAME.EXT (EXT: $QUADMESH_FORMAT, default obj) and OUT_DIR/NAME.json (the --stats of
# quadmesh remesh: the Table 1 row and the stage times), and skips an input whose output is newer, as
# quadmesh batch does; `cat OUT_DIR/*.json` collects the rows. The quadmesh run is $QUADMESH, default the one on
# PATH. Outside Slurm, SLURM_ARRAY_TASK_ID=3 scripts/slurm-batch.sh in out runs one task by hand.
#SBATCH --job-name=quadmesh
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=01:00:00
#SBATCH --output=quadmesh-%A_%a.log
set -euo pipefail
if (($# < 2)); then
  echo "usage: sbatch --array=0-N scripts/slurm-batch.sh IN_DIR OUT_DIR [remesh options]" >&2
  exit 2
fi
in_dir=$1 out_dir=$2
shift 2
task=${SLURM_ARRAY_TASK_ID:?"not a Slurm array task (set SLURM_ARRAY_TASK_ID)"}
quadmesh=${QUADMESH:-quadmesh}
format=${QUADMESH_FORMAT:-obj}

mapfile -t inputs < <(find "$in_dir" -maxdepth 1 -type f \( -iname '*.obj' -o -iname '*.off' -o -iname '*.ply' \
  -o -iname '*.stl' \) | LC_ALL=C sort)
if ((task >= ${#inputs[@]})); then
  echo "task $task: $in_dir has only ${#inputs[@]} meshes" >&2
  exit 2
fi
input=${inputs[$task]}
name=$(basename "${input%.*}")
output=$out_dir/$name.$format
mkdir -p "$out_dir"
if [ "$output" -nt "$input" ]; then
  echo "$input: skipped, $output is newer"
  exit 0
fi
# The threads of the task are the cores Slurm gave it, unless the options say otherwise.
threads=(--threads "${SLURM_CPUS_PER_TASK:-0}")
case " $* " in *" --threads"*) threads=() ;; esac
exec "$quadmesh" remesh "$input" -o "$output" --stats "$out_dir/$name.json" --quiet "${threads[@]}" "$@"
