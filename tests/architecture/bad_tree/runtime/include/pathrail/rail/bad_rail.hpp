// A rail header that includes motion: the layering check must refuse it.
#pragma once
#include "pathrail/motion/auto_dolly.hpp"
