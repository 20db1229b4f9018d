// The one place where the supervisor hands finished episodes' episode.db to the recorder.
#pragma once

#include "experimenter/archive.h"

namespace autoexp::experimenter {

/// The ingest function `autoexp run` uses: recorder::ingest_episode, after creating the
/// recorder's tables in the archive when they are missing.
IngestFunction recorder_ingest();

}  // namespace autoexp::experimenter
