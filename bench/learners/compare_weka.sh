#!/bin/sh
# Side-by-side benchmark: our J48 / REPTree against Weka 3.6.14 on the same generated
# 200,000-row table (10 attributes, 5% missing values), with the trees compared text for text.
# Usage: bench/learners/compare_weka.sh [BUILD_DIR] [REPEATS]
# Installs Weka (and Java) with apt-get if it is missing; CI does not need it.
set -eu
build=${1:-build}
repeats=${2:-3}
bench="$build/bin/learners_bench"
[ -x "$bench" ] || { echo "compare_weka.sh: $bench not built (cmake --build $build --target learners_bench)" >&2; exit 2; }
if [ ! -f /usr/share/java/weka.jar ]; then
  echo "installing weka (apt-get install -y weka) ..."
  apt-get install -y weka > /dev/null
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
W="java -Xmx2g -cp /usr/share/java/weka.jar"

echo "== autoexp (best of $repeats)"
"$bench" --repeats "$repeats" --out "$out" | tee "$out/ours.txt"
"$bench" --repeats "$repeats" --threads 2 --skip-mmvg | grep J48 || true

# Weka prints "Time taken to build model: X seconds"; take the best of the repeats.
best() { sort -n | head -1; }
echo "== Weka 3.6.14 (best of $repeats)"
j48_times=""; rep_times=""
i=0
while [ $i -lt "$repeats" ]; do
  $W weka.classifiers.trees.J48 -t "$out/bench.arff" -C 0.25 -M 2 -no-cv > "$out/weka.j48.out"
  j48_times="$j48_times $(sed -n 's/^Time taken to build model: \([0-9.]*\) seconds/\1/p' "$out/weka.j48.out")"
  $W weka.classifiers.trees.REPTree -t "$out/bench.arff" -no-cv > "$out/weka.rep.out"
  rep_times="$rep_times $(sed -n 's/^Time taken to build model: \([0-9.]*\) seconds/\1/p' "$out/weka.rep.out")"
  i=$((i + 1))
done
w_j48=$(echo $j48_times | tr ' ' '\n' | best)
w_rep=$(echo $rep_times | tr ' ' '\n' | best)
echo "Weka J48 build: $w_j48 s (runs:$j48_times)"
echo "Weka REPTree build: $w_rep s (runs:$rep_times)"

sed -n '/^J48 pruned tree/,/^Size of the tree/p' "$out/weka.j48.out" > "$out/weka.j48.txt"
sed -n '/^REPTree/,/^Size of the tree/p' "$out/weka.rep.out" > "$out/weka.rep.txt"
if cmp -s "$out/weka.j48.txt" "$out/ours.j48.txt"; then echo "J48 tree: identical to Weka's"; else echo "J48 tree: DIFFERS from Weka's"; fi
if cmp -s "$out/weka.rep.txt" "$out/ours.reptree.txt"; then echo "REPTree tree: identical to Weka's"; else echo "REPTree tree: DIFFERS from Weka's"; fi

ours_j48=$(sed -n 's/^J48 .*: \([0-9.]*\) s .*/\1/p' "$out/ours.txt")
ours_rep=$(sed -n 's/^REPTree .*: \([0-9.]*\) s .*/\1/p' "$out/ours.txt")
awk -v a="$w_j48" -v b="$ours_j48" -v c="$w_rep" -v d="$ours_rep" \
  'BEGIN { printf "speed-up (1 thread): J48 %.1fx, REPTree %.1fx\n", a / b, c / d }'
