# Recorder benchmark: enqueue rate/latency, ingest rate, stats time (prints its figures).
add_executable(recorder_bench recorder_bench.cpp)
target_link_libraries(recorder_bench PRIVATE autoexp::recorder autoexp::learners autoexp::build_info)
