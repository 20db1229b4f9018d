// Plug-in point of the recorder's ingest (recorder/ingest.h) into the supervisor.
#include "experimenter/ingest_glue.h"

namespace autoexp::experimenter {

// The recorder module (issue 3) replaces this with a call of
// recorder::ingest_episode(archive, episode_db, source_key).
IngestFunction recorder_ingest() { return {}; }

}  // namespace autoexp::experimenter
