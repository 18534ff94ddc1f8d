#!/usr/bin/env bash
# galata-study-mpi on 2 ranks against galata study run on 2 threads: the merged records must be
# bit-identical (--omit-timing), then a second MPI run refuses the folder without --resume and
# completes nothing new with it. Arguments: mpirun, galata-study-mpi, galata, the source tree.
set -euo pipefail
mpirun=$1 mpi=$2 galata=$3 src=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/study.yaml" <<YAML
model: $src/models/nt33a/nt33a-fc1.yaml
sweep:
  design: grid
  variables:
    altitude_m: {from: 0, to: 6000, count: 12}
    airspeed_m_s: {from: 40, to: 160, count: 25}
trim: {solver: newton}
analyses:
  per_loop: [margins, disk_margins]
  loops:
    - {name: bank, axis: lateral, inputs: [aileron_rad], outputs: [phi_rad], gain: 0.5}
YAML
"$galata" --omit-timing study run --study "$work/study.yaml" --output "$work/threads" --threads 2 > /dev/null
"$mpirun" -n 2 --oversubscribe "$mpi" --omit-timing --study "$work/study.yaml" --output "$work/mpi" > "$work/mpi.out"
grep -q "300 points in this shard on 2 ranks, 300 run now" "$work/mpi.out" || { cat "$work/mpi.out"; exit 1; }
ls "$work/mpi"/records-rank-1-of-2.jsonl "$work/mpi"/records-rank-2-of-2.jsonl > /dev/null
# both ranks did work: rank 0 between its hand-outs, rank 1 on its chunks
[ -s "$work/mpi/records-rank-1-of-2.jsonl" ] && [ -s "$work/mpi/records-rank-2-of-2.jsonl" ]
"$galata" study merge "$work/threads" --output "$work/m-threads" > /dev/null
"$galata" study merge "$work/mpi" --output "$work/m-mpi" > /dev/null
cmp "$work/m-threads/records.jsonl" "$work/m-mpi/records.jsonl"
cmp "$work/m-threads/summary.csv" "$work/m-mpi/summary.csv"
# an existing folder needs --resume; with it, nothing is recomputed
if "$mpirun" -n 2 --oversubscribe "$mpi" --omit-timing --study "$work/study.yaml" --output "$work/mpi" > /dev/null 2> "$work/err"; then
  echo "a folder with records was accepted without --resume"; exit 1
fi
grep -q "already holds records" "$work/err"
"$mpirun" -n 2 --oversubscribe "$mpi" --omit-timing --study "$work/study.yaml" --output "$work/mpi" --resume > "$work/again.out"
grep -q "0 run now, 300 already recorded" "$work/again.out" || { cat "$work/again.out"; exit 1; }
# continuation: ranks get whole lines, and still give the threaded run's records
sed -i 's/trim: {solver: newton}/trim: {solver: newton, start: continuation}/' "$work/study.yaml"
"$galata" --omit-timing study run --study "$work/study.yaml" --output "$work/threads-c" --threads 2 > /dev/null
"$mpirun" -n 2 --oversubscribe "$mpi" --omit-timing --study "$work/study.yaml" --output "$work/mpi-c" > /dev/null
"$galata" study merge "$work/threads-c" --output "$work/m-threads-c" > /dev/null
"$galata" study merge "$work/mpi-c" --output "$work/m-mpi-c" > /dev/null
cmp "$work/m-threads-c/records.jsonl" "$work/m-mpi-c/records.jsonl"
grep -q '"trim_start":"continuation"' "$work/m-mpi-c/records.jsonl"
echo "galata-study-mpi: 2 ranks gave the threaded run's records, cold and under continuation"
