/* The installed srpctl/version.hpp from C99. */
#include "srpctl/version.hpp"

const char* consumer_srpctl_version(void) { return SRPCTL_VERSION_STRING; }
