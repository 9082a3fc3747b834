#!/bin/bash
# The MPI study runner (studies/study/mpi_job.h) under a real `mpirun -np 2` (Debian's OpenMPI):
#  1. the smoke study over 2 ranks x 1 thread writes tables byte-identical to a threaded run, each
#     rank flying some of the trials into its own journal;
#  2. a larger run killed with SIGKILL (the whole process group) mid-way and resumed with
#     `mpirun -np 2 --resume`, or with 3 ranks (a new rank's journal created while the others read
#     theirs), writes the same tables as an uninterrupted run;
#  3. the journals of a killed MPI run resume on threads alone (no MPI) to the same tables.
# As root (CI), OpenMPI needs OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM); shared memory and loopback only.
# usage: mpi_study_test.sh DECKWAKE SOURCE_DIR
set -euo pipefail
deckwake="$1"
source_dir="$2"
work="$(mktemp -d /tmp/deckwake-mpi.XXXXXX)"
trap 'rm -rf "${work}"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
# Under AddressSanitizer (.ci/sanitizers/with-options address) the ranks run without leak detection:
# OpenMPI's components are dlopen'ed and closed again at MPI_Finalize, and what they leave allocated is
# reported with frames of an unloaded module, which no suppression file can name. The same study code
# runs with leak detection in every threaded run of this test and of the rest of the suite.
mpirun_env=()
[ -z "${ASAN_OPTIONS:-}" ] || mpirun_env=(-x "ASAN_OPTIONS=${ASAN_OPTIONS}:detect_leaks=0")
mpirun_2=(mpirun -np 2 --oversubscribe --bind-to none "${mpirun_env[@]}")
tables=(trials.csv envelope.csv envelope.json worst_trial.csv)

same_tables() {  # RUN_A RUN_B WHAT
  for f in "${tables[@]}"; do
    if ! cmp -s "$1/$f" "$2/$f"; then echo "FAIL: $3: $f differs"; exit 1; fi
  done
  echo "ok: $3: ${tables[*]} byte-identical"
}

# 1. The smoke study: 2 ranks vs 2 threads.
smoke="${source_dir}/studies/examples/smoke.json"
"${deckwake}" run "${smoke}" --out "${work}/threads" --threads 2 --quiet
"${mpirun_2[@]}" "${deckwake}" run "${smoke}" --out "${work}/mpi" --threads 1 --quiet
same_tables "${work}/threads" "${work}/mpi" "smoke study, mpirun -np 2 vs 2 threads"
grep -q '"mpi_ranks": 2' "${work}/mpi/manifest.json" || { echo "FAIL: the manifest does not record 2 MPI ranks"; exit 1; }
for r in 0 1; do
  records=$(($(wc -l < "${work}/mpi/journal.rank-${r}") - 1))
  [ "${records}" -gt 0 ] || { echo "FAIL: rank ${r} flew no trial (its journal is empty)"; exit 1; }
  echo "ok: rank ${r} flew ${records} trials"
done

# 2. A larger study killed mid-way and resumed on 2 ranks. The study file is copied with its
# relative paths made absolute and more trials per cell.
big="${work}/big.json"
# 12 trials per cell (384 trials); 4 (128) in a sanitizer build (DECKWAKE_SANITIZER_SLOWDOWN set by
# tests/CMakeLists.txt), which flies ten times slower: the kill after 40 records still lands mid-run.
per_cell=12
[ "${DECKWAKE_SANITIZER_SLOWDOWN:-1}" = 1 ] || per_cell=4
sed -e "s#\"\.\./#\"${source_dir}/studies/#g" -e "s/\"trials_per_cell\": 2/\"trials_per_cell\": ${per_cell}/" "${smoke}" > "${big}"
"${deckwake}" run "${big}" --out "${work}/big_threads" --threads 2 --quiet
setsid "${mpirun_2[@]}" "${deckwake}" run "${big}" --out "${work}/big_mpi" --threads 1 --quiet &
launcher=$!
for _ in $(seq 1 3000); do  # up to 300 s (a sanitizer build is slower) for 40 journal records
  n=$(cat "${work}"/big_mpi/journal.rank-* 2>/dev/null | wc -l || true)
  [ "${n}" -ge 42 ] && break
  kill -0 "${launcher}" 2>/dev/null || break
  sleep 0.1
done
kill -KILL -- "-${launcher}" 2>/dev/null || true
wait "${launcher}" 2>/dev/null || true
sleep 0.5
[ ! -f "${work}/big_mpi/trials.csv" ] || { echo "FAIL: the run finished before it was killed (no resume tested)"; exit 1; }
killed=$(cat "${work}"/big_mpi/journal.rank-* | wc -l)
echo "ok: killed with $((killed - 2)) trials in the journals"
cp -r "${work}/big_mpi" "${work}/big_threaded_resume"
cp -r "${work}/big_mpi" "${work}/big_three_ranks"
"${mpirun_2[@]}" "${deckwake}" run "${big}" --out "${work}/big_mpi" --threads 1 --resume --quiet
same_tables "${work}/big_threads" "${work}/big_mpi" "killed mpirun -np 2 run resumed on 2 ranks vs uninterrupted"
mpirun -np 3 --oversubscribe --bind-to none "${mpirun_env[@]}" "${deckwake}" run "${big}" --out "${work}/big_three_ranks" --threads 1 --resume --quiet
same_tables "${work}/big_threads" "${work}/big_three_ranks" "killed mpirun -np 2 run resumed on 3 ranks vs uninterrupted"

# 3. The killed run's rank journals resumed without MPI.
"${deckwake}" run "${big}" --out "${work}/big_threaded_resume" --threads 2 --resume --quiet
same_tables "${work}/big_threads" "${work}/big_threaded_resume" "killed MPI run resumed on threads vs uninterrupted"
echo "mpi_study_test: all checks passed"
