#!/bin/sh
# Side-by-side benchmark: our J48 / REPTree against Weka 3.6.14 on the same generated
# 200,000-row table (10 attributes, 5% missing values), with the trees compared text for text.
# The runs alternate (ours, Weka J48, Weka REPTree, ours, ...) so that other jobs on a shared
# machine disturb both sides alike; both wall time and the CPU time of the building thread
# are reported (WekaBuildTime.java times Weka's buildClassifier in a fresh JVM), and one run
# of Weka's own command line (-t FILE -no-cv) shows its "Time taken to build model" and tree.
# Usage: bench/learners/compare_weka.sh [BUILD_DIR] [REPEATS]
# Installs Weka (and Java) with apt-get if it is missing; CI does not need it.
set -eu
here=$(dirname "$0")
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
jar=/usr/share/java/weka.jar
javac -cp "$jar" -d "$out" "$here/WekaBuildTime.java"
W="java -Xmx2g -cp $jar:$out"

"$bench" --repeats 3 --skip-trees
i=0
while [ $i -lt "$repeats" ]; do
  "$bench" --repeats 1 --skip-mmvg --out "$out" >> "$out/ours.txt"
  $W WekaBuildTime "$out/bench.arff" j48 "$out/weka.j48.out" >> "$out/weka.txt"
  $W WekaBuildTime "$out/bench.arff" reptree "$out/weka.rep.out" >> "$out/weka.txt"
  i=$((i + 1))
done
cat "$out/ours.txt" "$out/weka.txt"

# Best (smallest) of the repeats: field 1 = wall, field 2 = CPU.
ours() { sed -n "s/^$1 .*: \([0-9.]*\) s (best of 1; cpu \([0-9.]*\) s).*/\1 \2/p" "$out/ours.txt"; }
weka() { sed -n "s/^$1 wall \([0-9.]*\) cpu \([0-9.]*\)/\1 \2/p" "$out/weka.txt"; }
best() { cut -d' ' -f"$1" | sort -n | head -1; }
oj_w=$(ours J48 | best 1); oj_c=$(ours J48 | best 2)
or_w=$(ours REPTree | best 1); or_c=$(ours REPTree | best 2)
wj_w=$(weka j48 | best 1); wj_c=$(weka j48 | best 2)
wr_w=$(weka reptree | best 1); wr_c=$(weka reptree | best 2)

sed -n '/^J48 pruned tree/,/^Size of the tree/p' "$out/weka.j48.out" > "$out/weka.j48.txt"
sed -n '/^REPTree/,/^Size of the tree/p' "$out/weka.rep.out" > "$out/weka.rep.txt"
if cmp -s "$out/weka.j48.txt" "$out/ours.j48.txt"; then echo "J48 tree: identical to Weka's"; else echo "J48 tree: DIFFERS from Weka's"; fi
if cmp -s "$out/weka.rep.txt" "$out/ours.reptree.txt"; then echo "REPTree tree: identical to Weka's"; else echo "REPTree tree: DIFFERS from Weka's"; fi

echo "best of $repeats alternating runs, 1 thread:"
echo "            ours wall  ours cpu  Weka wall  Weka cpu  ratio wall  ratio cpu"
awk -v a="$oj_w" -v b="$oj_c" -v c="$wj_w" -v d="$wj_c" \
  'BEGIN { printf "J48      %9.3f s %7.3f s %8.3f s %7.3f s %9.1fx %8.1fx\n", a, b, c, d, c / a, d / b }'
awk -v a="$or_w" -v b="$or_c" -v c="$wr_w" -v d="$wr_c" \
  'BEGIN { printf "REPTree  %9.3f s %7.3f s %8.3f s %7.3f s %9.1fx %8.1fx\n", a, b, c, d, c / a, d / b }'

echo "Weka's command line (java ... weka.classifiers.trees.J48 -t bench.arff -no-cv):"
$W weka.classifiers.trees.J48 -t "$out/bench.arff" -no-cv > "$out/weka.cli.out"
grep "^Time taken to build model" "$out/weka.cli.out"
sed -n '/^J48 pruned tree/,/^Size of the tree/p' "$out/weka.cli.out" | cmp -s - "$out/ours.j48.txt" &&
  echo "its tree: identical to ours" || echo "its tree: DIFFERS from ours"
