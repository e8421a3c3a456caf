// An importer source that includes tools: the layering check must refuse it.
#include "pathrail/tools/flatten.hpp"
