// A test worker that writes a real episode.db through the recorder, as the tablesetter does:
// `em_worker` records a small task tree; `em_worker garbage` writes a broken episode.db.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "recorder/recorder.h"

int main(int argc, char** argv) {
  const char* dir = std::getenv("AUTOEXP_EPISODE_DIR");
  if (!dir) return 2;
  const std::string db = std::string(dir) + "/episode.db";
  if (argc > 1 && std::string(argv[1]) == "garbage") {
    std::ofstream(db) << "this is not an SQLite database";
  } else {
    double sim_time = 0;
    autoexp::recorder::RecorderOptions options;
    options.episode_db = db;
    options.clock = [&] { return sim_time; };
    autoexp::recorder::Recorder recorder(options);
    {
      auto root = recorder.begin_context("set-table");
      root.rtp("seed", std::getenv("AUTOEXP_SEED") ? std::getenv("AUTOEXP_SEED") : "?");
      sim_time = 1.5;
      auto fetch = root.child("fetch-object");
      fetch.rtp("arm", "left");
      sim_time = 3.0;
    }
    recorder.set_outcome("table-set");
    recorder.finish();
  }
  std::printf("worker: done\n");
  return 0;
}
