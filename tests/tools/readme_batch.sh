#!/usr/bin/env bash
# CTest script: the README's GNU parallel example runs as shown (its ```sh block of the Batch section, with the
# quadmesh under test first on PATH) on three small meshes; with `slurm`, one task of scripts/slurm-batch.sh.
# tests/tools/readme_batch.sh parallel|slurm README QUADMESH SOURCE_DIR WORK_DIR
set -euo pipefail
mode=$1 readme=$2 quadmesh=$3 source_dir=$4 work=$5
rm -rf "$work"
mkdir -p "$work/in"
cp "$source_dir/samples/fandisk.obj" "$source_dir/samples/chassis_upright.obj" "$work/in/"
# A cube of six quads, written here.
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' \
  >"$work/in/cube.obj"
export PATH="$(dirname "$quadmesh"):$PATH"
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
case $mode in
  parallel)
    # The first ```sh block after "## Batch", run line by line as a user would paste it.
    example=$(awk '/^## Batch/ {batch = 1} batch && /^```sh$/ {inside = 1; next} inside && /^```$/ {exit} inside' "$readme")
    [ -n "$example" ] || fail "no \`\`\`sh block in the Batch section of $readme"
    echo "$example"
    bash -euo pipefail -c "$example"
    for name in fandisk chassis_upright cube; do
      [ -s "out/$name.obj" ] || fail "no out/$name.obj"
      grep -q '"table1"' "out/$name.json" || fail "out/$name.json has no Table 1 row"
    done
    ;;
  slurm)
    # Task 1 of the array is the second mesh by name (chassis_upright, cube, fandisk): the cube.
    SLURM_ARRAY_TASK_ID=1 "$source_dir/scripts/slurm-batch.sh" in out --delta 10%
    [ -s out/cube.obj ] && [ -s out/cube.json ] || fail "task 1 wrote no out/cube.obj and out/cube.json"
    [ "$(ls out | wc -l)" = 2 ] || fail "task 1 wrote more than its mesh: $(ls out)"
    SLURM_ARRAY_TASK_ID=1 "$source_dir/scripts/slurm-batch.sh" in out | grep -q skipped || fail "the rerun did not skip"
    if SLURM_ARRAY_TASK_ID=3 "$source_dir/scripts/slurm-batch.sh" in out 2>/dev/null; then fail "task 3 of 3 meshes ran"; fi
    ;;
  *) fail "mode $mode" ;;
esac
echo "ok"
