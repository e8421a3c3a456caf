// A motion header that includes a tools header: the layering check must refuse it.
#pragma once
#include "pathrail/tools/svg.hpp"
