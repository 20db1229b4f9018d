#!/bin/sh
# Regenerates testdata/weka-3.6.14/cli/: Weka 3.6.14's own evaluation text (cross-validation
# and test-set error) for a few example files, the reference for `autoexp tree`'s output.
# Needs Weka (apt-get install -y weka); the tests themselves do not.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
data="$here/testdata/arff"
out="$here/testdata/weka-3.6.14/cli"
W="java -cp /usr/share/java/weka.jar"
mkdir -p "$out"
for name in vote soybean credit-g iris; do
  $W weka.classifiers.trees.J48 -t "$data/$name.arff" -s 1 -C 0.25 -M 2 |
    sed -n '/^=== Stratified cross-validation ===/,$p' > "$out/$name.j48.cv.txt"
done
for name in cpu labor glass; do
  $W weka.classifiers.trees.REPTree -t "$data/$name.arff" -s 1 |
    sed -n '/^=== .*ross-validation ===/,$p' > "$out/$name.reptree.cv.txt"
done
$W weka.classifiers.trees.J48 -t "$data/segment-challenge.arff" -T "$data/segment-test.arff" |
  sed -n '/^=== Error on test data ===/,$p' > "$out/segment.j48.test.txt"
