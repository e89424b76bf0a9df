/* The version of the library actually linked (fretwear_version.h holds the
 * header's). */
#include "fw_base.h"

int fw_version_number(void) { return FW_VERSION_NUMBER; }
const char *fw_version_string(void) { return FW_VERSION_STRING; }
