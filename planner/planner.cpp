// Module-level facts of autoexp::planner.
#include "planner/planner.h"

#include <ompl/config.h>

#define AUTOEXP_STR2(x) #x
#define AUTOEXP_STR(x) AUTOEXP_STR2(x)

namespace autoexp::planner {

// OMPL_VERSION is empty in Debian's 1.5.2 config.h; the numeric parts are right.
const char* ompl_version() {
  return AUTOEXP_STR(OMPL_MAJOR_VERSION) "." AUTOEXP_STR(OMPL_MINOR_VERSION) "." AUTOEXP_STR(
      OMPL_PATCH_VERSION);
}

}  // namespace autoexp::planner
