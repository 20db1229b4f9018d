# Learners benchmarks: J48 / REPTree build time on a generated 200,000-row table, MMVG fit on
# 100,000 4-D points; compare_weka.sh runs Weka 3.6.14 on the same ARFF side by side.
add_executable(learners_bench learners_bench.cpp)
target_link_libraries(learners_bench PRIVATE autoexp::learners)
