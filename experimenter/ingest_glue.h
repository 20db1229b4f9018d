// The one place where the supervisor hands finished episodes' episode.db to the recorder.
#pragma once

#include "experimenter/archive.h"

namespace autoexp::experimenter {

/// The ingest function `autoexp run` uses: the recorder's ingest_episode once the recorder
/// module provides it; an empty function (episode.db left in the episode directory, not
/// copied into the archive) until then.
IngestFunction recorder_ingest();

}  // namespace autoexp::experimenter
