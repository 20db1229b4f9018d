// Human and JSON renderings of campaign status (`autoexp status`, end of `autoexp run`).
#pragma once

#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "experimenter/archive.h"

namespace autoexp::experimenter {

/// A few lines per campaign: name, state, episodes by run status, attempts, duplicates.
void print_status(std::FILE* out, const CampaignStatus& status);
/// The same as a JSON array of objects.
nlohmann::json status_json(const std::vector<CampaignStatus>& statuses);

}  // namespace autoexp::experimenter
