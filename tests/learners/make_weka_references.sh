#!/bin/sh
# Regenerates testdata/weka-3.6.14/cli/ (Weka 3.6.14's own cross-validation and test-set
# error text, the reference for `autoexp tree`'s output) and options/ (J48 and REPTree trees
# under other options than the defaults).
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

# J48 and REPTree with other options: the printed trees (testdata/weka-3.6.14/options/).
opt="$here/testdata/weka-3.6.14/options"
mkdir -p "$opt"
for f in "$data"/*.arff; do
  name=$(basename "$f" .arff)
  case $name in cpu*) ;; *)
    for o in "-U -M 2" "-B -C 0.25 -M 2" "-S -C 0.25 -M 2" "-R -N 3 -Q 1 -M 2" "-C 0.1 -M 5" "-U -B -M 1"; do
      tag=$(echo "$o" | tr -d ' ')
      $W weka.classifiers.trees.J48 -t "$f" $o -no-cv -v | sed -n '/^J48 /,/^Size of the tree/p' \
        > "$opt/$name.j48$tag.txt"
    done ;;
  esac
  for o in "-M 2 -V 0.001 -N 3 -S 1 -L 3" "-M 5 -V 0.01 -N 5 -S 7 -L -1" "-M 1 -V 0.001 -P -L 4"; do
    tag=$(echo "$o" | tr -d ' ')
    $W weka.classifiers.trees.REPTree -t "$f" $o -no-cv -v | sed -n '/^REPTree/,/^Size of the tree/p' \
      > "$opt/$name.reptree$tag.txt"
  done
done
