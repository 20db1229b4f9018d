// Plug-in point of the recorder's ingest (recorder/ingest.h) into the supervisor.
#include "experimenter/ingest_glue.h"

#include "recorder/ingest.h"

namespace autoexp::experimenter {

IngestFunction recorder_ingest() {
  return
      [](sqlite3* archive, const std::filesystem::path& episode_db, const std::string& source_key) {
        recorder::ensure_schema(archive);  // idempotent; cheap next to an episode
        const recorder::IngestResult r = recorder::ingest_episode(archive, episode_db, source_key);
        IngestOutcome outcome;
        outcome.em_episode_id = r.em_episode_id;
        outcome.task_outcome = r.outcome;
        outcome.complete = r.complete;
        return outcome;
      };
}

}  // namespace autoexp::experimenter
